#include "offline/factor_pca.h"

#include <gtest/gtest.h>
