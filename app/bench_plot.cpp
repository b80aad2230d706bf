#include "app/bench_plot.h"
