#include "offline/randomized_svd.h"
