#include "offline/segmentation.h"

#include <gtest/gtest.h>
