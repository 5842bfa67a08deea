#include "f7.h"
#include "f7.h"
