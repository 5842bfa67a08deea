vs.1.1
; f0.h includes f1.h twice, f1.h f2.h twice, ...: 2^9 inclusions of f9.h
#include "f0.h"
mov oPos, v0
