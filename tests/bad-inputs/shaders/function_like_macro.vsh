vs_1_1
#define F(x) x
dcl_position v0
mov oPos, v0
