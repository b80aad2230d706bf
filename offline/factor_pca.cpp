#include "offline/factor_pca.h"
