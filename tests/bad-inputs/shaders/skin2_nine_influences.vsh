; Two-bone matrix-palette skinning with per-vertex lighting, DirectX 9 dialect
; (dcl): UBYTE4 blend indices (raw bytes 0..255, VK_FORMAT_R8G8B8A8_USCALED).
; Inputs: v0 position, v1.x weight of bone 0; bone 1 gets 1 - v1.x, v2 blend indices,
; v3 normal, v7 texture coordinate 0.
;
; Constants (the app uploads them; registers as the interface lines say):
;   c0      literal (0, 1, 0.5, 3)
;   c1..c4  view-projection matrix, one row per register (m4x4-ready: the
;           transpose of the column-major matrix)
;   c5      unit direction toward the light, world space (w unused)
;   c6      material diffuse * light colour (w: 0)
;   c7      ambient colour (w: 1, the output alpha)
;   c9..    bone palette, world space: 3 registers per bone, the rows of the
;           3x4 matrix model(bone) * inverse bind
; Outputs: oPos clip space; oD0 = ambient + diffuse * max(N.L, 0) (through
; lit); oD1 = 0 (no specular); oT0 = the texture coordinate.
;
; @input position v0
; @input weights v1
; @input indices v2 ubyte4
; @input normal v3
; @input texcoord v7
; @influences 9
; @palette c9 rows=3 space=world
; @viewprojection c1 layout=rows
; @light-direction c5 space=world
; @diffuse c6
; @ambient c7
; @literal c0 0 1 0.5 3
vs_1_1
dcl_position v0
dcl_blendweight v1
dcl_blendindices v2
dcl_normal v3
dcl_texcoord0 v7

mul r1, v2, c0.wwww                   ; UBYTE4 index * 3 registers per bone
add r0.w, c0.y, -v1.x                 ; the last weight: 1 - w0

mov a0.x, r1.x
m4x3 r2.xyz, v0, c[a0.x + 9]
m3x3 r3.xyz, v3, c[a0.x + 9]
mul r4.xyz, r2.xyz, v1.xxx
mul r5.xyz, r3.xyz, v1.xxx

mov a0.x, r1.y
m4x3 r2.xyz, v0, c[a0.x + 9]
m3x3 r3.xyz, v3, c[a0.x + 9]
mad r4.xyz, r2.xyz, r0.www, r4.xyz
mad r5.xyz, r3.xyz, r0.www, r5.xyz

mov r4.w, c0.y
m4x4 oPos, r4, c1

dp3 r5.w, r5.xyz, r5.xyz                ; normalise the blended normal
rsq r5.w, r5.w
mul r5.xyz, r5.xyz, r5.www

dp3 r6.x, r5.xyz, c5.xyz                ; N.L
mov r6.yzw, c0.xxx                      ; no specular term
lit r7, r6                              ; r7.y = max(N.L, 0)
mul r8, r7.yyyy, c6                     ; one constant register per instruction
add oD0, r8, c7
mov oD1, c0.xxxx
mov oT0.xy, v7.xy
