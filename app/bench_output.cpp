#include "app/bench_output.h"
