#include "f2.h"
#include "f2.h"
