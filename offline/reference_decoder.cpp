#include "offline/reference_decoder.h"
