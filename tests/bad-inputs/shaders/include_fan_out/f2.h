#include "f3.h"
#include "f3.h"
