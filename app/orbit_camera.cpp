#include "app/orbit_camera.h"
