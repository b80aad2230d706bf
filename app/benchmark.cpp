#include "app/benchmark.h"
