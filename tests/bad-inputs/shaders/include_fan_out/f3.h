#include "f4.h"
#include "f4.h"
