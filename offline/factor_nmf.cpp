#include "offline/factor_nmf.h"
