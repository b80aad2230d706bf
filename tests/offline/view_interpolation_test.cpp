#include "offline/view_interpolation.h"

#include <gtest/gtest.h>
