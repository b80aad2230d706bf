#include "app/window_surface.h"
