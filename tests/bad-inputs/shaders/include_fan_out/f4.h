#include "f5.h"
#include "f5.h"
