#include "include_cycle_a.inc"
