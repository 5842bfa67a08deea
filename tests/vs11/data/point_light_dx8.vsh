; Point light with distance attenuation, Blinn specular through lit, and linear fog.
; DX8 style. v0 world position, v3 world normal (unit length).
vs.1.1
#define CV_VIEWPROJ   4   // c4..c7
#define CV_LIGHT_POS  10
#define CV_ATTEN      11  // (k0, k1, k2, 0)
#define CV_EYE_POS    12
#define CV_FOG        13  // (0, 1, fog end, 1 / (fog end - fog start))
#define CV_POWER      14  // x = specular power

m4x4 oPos, v0, c[CV_VIEWPROJ]

sub r0, c[CV_LIGHT_POS], v0     ; L, unnormalised
dp3 r0.w, r0, r0                ; d^2
rsq r1.w, r0.w                  ; 1/d
mul r1.xyz, r0, r1.w            ; L
dst r2, r0.wwww, r1.wwww        ; (1, d, d^2, 1/d)
dp3 r2.w, r2, c[CV_ATTEN]       ; k0 + k1 d + k2 d^2
rcp r2.w, r2.w                  ; attenuation

sub r3, c[CV_EYE_POS], v0       ; V, unnormalised
dp3 r3.w, r3, r3
rsq r3.w, r3.w
mul r3.xyz, r3, r3.w
add r4.xyz, r1, r3              ; H = normalize(L + V)
dp3 r4.w, r4, r4
rsq r4.w, r4.w
mul r4.xyz, r4, r4.w

dp3 r5.x, v3, r1                ; N.L
dp3 r5.y, v3, r4                ; N.H
mov r5.w, c[CV_POWER].x
lit r6, r5
mul oD0, r6.y, r2.w
mul oD1, r6.z, r2.w

rcp r7.x, r3.w                  ; eye distance
add r7.x, c[CV_FOG].z, -r7.x
mul oFog.x, r7.x, c[CV_FOG].w
