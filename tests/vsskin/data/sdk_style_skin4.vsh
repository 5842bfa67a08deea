; A four-bone skinning shader written the way the DirectX 8 SDK's indexed
; skinning sample laid out its constants, not the way shaders/skin/ does:
; a world-VIEW palette of 4 registers per bone (m4x3 reads three of them),
; the projection alone in c2..c5, the light direction in view space, and
; literal c0 = (1, 0, 0, 1020.01) (1020.01 = 255 * 4 for D3DCOLOR indices).
; Texture coordinates arrive in v4. There are no annotations: the interface
; is in sdk_style_skin4.binding, as it would be for a shader from elsewhere.
vs.1.1
mul r1, v2.zyxw, c0.wwww        ; D3DCOLOR bytes -> register offsets
dp3 r0.w, v1, c0.xxxx           ; w0 + w1 + w2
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

dp3 r5.w, r5, r5
rsq r5.w, r5.w
mul r5, r5, r5.w

dp3 r6.x, r5, c1                ; N.L in view space
mov r6.yzw, c0.yyy
lit r6, r6
mul r7, r6.yyyy, c8
add oD0, r7, c7
mov oT0.xy, v4
