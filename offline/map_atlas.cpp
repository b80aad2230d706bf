#include "offline/map_atlas.h"
