// The same two-bone skinning shader for the DirectX 9 assembler.
vs_1_1
dcl_position v0
dcl_blendweight v1
dcl_blendindices v2
dcl_normal v3
dcl_texcoord v7
def c0, 0, 1, 0.5, 765.01

mul r1, v2.zyxw, c0.wwww
mov a0.x, r1.x
m4x3 r0, v0, c[a0.x + 9]       ; no mask: m4x3 writes .xyz
m3x3 r2.xyz, v3, c[9 + a0.x]
mov a0.x, r1.y
m4x3 r3.xyz, v0, c[a0.x + 9]
m3x3 r4.xyz, v3, c[a0.x + 9]
add r5.x, -v1.x, c0.y
mul r0.xyz, r0.xyz, v1.xxx
mad r0.xyz, r3.xyz, r5.xxx, r0.xyz
mov r0.w, c0.y
mul r2.xyz, r2.xyz, v1.x
mad r2.xyz, r4.xyz, r5.x, r2.xyz
dp3 r2.w, r2, r2
rsq r2.w, r2.w
mul r2.xyz, r2, r2.w
m4x4 oPos, r0, c2
dp3 r1.x, r2, c1
max oD0, r1.x, c0.x
mov oT0.xy, v7
