#include "offline/bc1_encode.h"

#include <gtest/gtest.h>
