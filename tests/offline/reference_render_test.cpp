#include "offline/reference_render.h"

#include <gtest/gtest.h>
