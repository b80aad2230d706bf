#include "offline/reference_decoder.h"

#include <gtest/gtest.h>
