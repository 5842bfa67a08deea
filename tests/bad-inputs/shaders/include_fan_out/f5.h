#include "f6.h"
#include "f6.h"
