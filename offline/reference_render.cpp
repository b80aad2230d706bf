#include "offline/reference_render.h"
