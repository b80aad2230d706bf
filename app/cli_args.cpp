#include "app/cli_args.h"
