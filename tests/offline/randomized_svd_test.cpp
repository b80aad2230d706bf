#include "offline/randomized_svd.h"

#include <gtest/gtest.h>
