#include "offline/map_atlas.h"

#include <gtest/gtest.h>
