#include "f8.h"
#include "f8.h"
