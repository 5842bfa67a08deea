#include "f1.h"
#include "f1.h"
