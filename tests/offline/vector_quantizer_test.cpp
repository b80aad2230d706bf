#include "offline/vector_quantizer.h"

#include <gtest/gtest.h>
