#include "offline/view_interpolation.h"
