#include "app/png_io.h"
