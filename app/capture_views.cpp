#include "app/capture_views.h"
