#include "app/screenshot.h"
