#include "f9.h"
#include "f9.h"
