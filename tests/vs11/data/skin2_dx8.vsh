; Two-bone matrix-palette skinning, DirectX 8 SDK style (no declarations).
; v0 position, v1.x blend weight of bone 0, v2 blend indices as D3DCOLOR,
; v3 normal, v7 texcoord0. Bones are 3 registers each from CV_BONESTART.
vs.1.1
#include "skin_consts.h"

// D3DCOLOR arrives as (R, G, B, A) / 255: .zyxw gives the bytes in memory order.
mul r1, v2.zyxw, c[CV_CONSTANTS].wwww      ; * 765.01 = index * 3

mov a0.x, r1.x                             ; first bone
m4x3 r0.xyz, v0, c[a0.x + CV_BONESTART]
m3x3 r2.xyz, v3, c[a0.x + CV_BONESTART]

mov a0.x, r1.y                             ; second bone
m4x3 r3.xyz, v0, c9[a0.x]
m3x3 r4.xyz, v3, c9[a0.x]

/* blend: p = p0 * w + p1 * (1 - w) */
add r5.x, -v1.x, c[CV_CONSTANTS].y
mul r0.xyz, r0.xyz, v1.xxx
mad r0.xyz, r3.xyz, r5.xxx, r0.xyz
mov r0.w, c[CV_CONSTANTS].y
mul r2.xyz, r2.xyz, v1.x
mad r2.xyz, r4.xyz, r5.x, r2.xyz

dp3 r2.w, r2, r2                           ; normalize
rsq r2.w, r2.w
mul r2.xyz, r2, r2.w

m4x4 oPos, r0, c[CV_WORLDVIEWPROJ]

dp3 r1.x, r2, c[CV_LIGHT_DIR]
max oD0, r1.x, c[CV_CONSTANTS].x
mov oT0.xy, v7;
