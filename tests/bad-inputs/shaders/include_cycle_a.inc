#include "include_cycle_b.inc"
