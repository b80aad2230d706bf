#include "app/image_error.h"
