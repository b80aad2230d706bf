#include "app/overlay_text.h"
