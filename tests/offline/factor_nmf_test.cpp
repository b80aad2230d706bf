#include "offline/factor_nmf.h"

#include <gtest/gtest.h>
