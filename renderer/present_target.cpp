#include "renderer/present_target.h"
