; A four-bone skinning shader of ours in the constant layout of the DirectX 8
; SDK's SkinnedMesh sample (skinmesh4.vsh), for `skinview compare` tests:
;   c0      (1, specular power, 0, 1020.01): 1020.01 = 255.0025 * 4 registers per bone
;   c1      unit direction toward the light, view space
;   c2..c5  projection (rows, for m4x4)
;   c6      specular colour (ours: the SDK left c6 free)
;   c7      ambient, c8 diffuse
;   c9..    bone palette in view space: view * bone * inverse bind, 4 registers per bone
; Inputs by the DX8 register convention: v0 position, v1.xyz the weights of bones
; 0 to 2 (bone 3 gets 1 - the others), v2 D3DCOLOR blend indices, v3 normal,
; v7 texture coordinate. No annotations: sdk_skinmesh4.binding is its interface, as
; for a shader from elsewhere. The specular term uses `lit` with x = 1, so that it
; is continuous in the normal (lit's usual x = N.L would switch it off at a
; silhouette, a discontinuity no tolerance can bridge).
vs.1.1
mul r1, v2.zyxw, c0.wwww        ; D3DCOLOR bytes -> register offsets
dp3 r0.w, v1.xyz, c0.xxx        ; w0 + w1 + w2
add r0.w, -r0.w, c0.x           ; w3 = 1 - (w0 + w1 + w2)

mov a0.x, r1.x
m4x3 r4.xyz, v0, c[a0.x + 9]
m3x3 r5.xyz, v3, c[a0.x + 9]
mul r4.xyz, r4.xyz, v1.xxx
mul r5.xyz, r5.xyz, v1.xxx

mov a0.x, r1.y
m4x3 r2.xyz, v0, c[a0.x + 9]
m3x3 r3.xyz, v3, c[a0.x + 9]
mad r4.xyz, r2.xyz, v1.yyy, r4.xyz
mad r5.xyz, r3.xyz, v1.yyy, r5.xyz

mov a0.x, r1.z
m4x3 r2.xyz, v0, c[a0.x + 9]
m3x3 r3.xyz, v3, c[a0.x + 9]
mad r4.xyz, r2.xyz, v1.zzz, r4.xyz
mad r5.xyz, r3.xyz, v1.zzz, r5.xyz

mov a0.x, r1.w
m4x3 r2.xyz, v0, c[a0.x + 9]
m3x3 r3.xyz, v3, c[a0.x + 9]
mad r4.xyz, r2.xyz, r0.www, r4.xyz
mad r5.xyz, r3.xyz, r0.www, r5.xyz

mov r4.w, c0.x
m4x4 oPos, r4, c2               ; projection only: r4 is in view space

dp3 r5.w, r5.xyz, r5.xyz        ; normalise the blended normal
rsq r5.w, r5.w
mul r5.xyz, r5.xyz, r5.www

dp3 r6.x, r5.xyz, c1.xyz        ; N.L in view space
mov r6.yzw, c0.zzz
lit r6, r6                      ; r6.y = max(N.L, 0)
mul r7, r6.yyyy, c8
add oD0, r7, c7

mov r8.xyz, c0.zzx               ; the direction to a distant viewer (0, 0, 1) ...
add r8.xyz, r8.xyz, c1.xyz      ; ... plus L
dp3 r8.w, r8.xyz, r8.xyz
rsq r8.w, r8.w
mul r8.xyz, r8.xyz, r8.www      ; the half vector H
dp3 r9.y, r5.xyz, r8.xyz        ; N.H
mov r9.x, c0.x
mov r9.w, c0.y                  ; the power
lit r10, r9                     ; r10.z = max(N.H, 0) ^ power
mul oD1, r10.zzzz, c6
mov oT0.xy, v7.xy
