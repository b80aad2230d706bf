#include "app/viewer.h"
