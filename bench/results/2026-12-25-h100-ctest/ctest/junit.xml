<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="265"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="300"
	timestamp="2026-12-25T05:59:25"
	>
	<testcase name="10_pbr_address_space_300mb" classname="10_pbr_address_space_300mb" time="0.363629" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 300000 &amp;&amp; exec "$0";/work/main/build/ci/bin/10_pbr
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: the address-space limit (ulimit -v) is 292 MiB; the chapters need at least 1024 MiB, about 830 MiB of which the Vulkan driver, its compiler and the validation layer reserve before the first frame

</system-out>
	</testcase>
	<testcase name="11_compute_particles_address_space_300mb" classname="11_compute_particles_address_space_300mb" time="0.211349" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 300000 &amp;&amp; exec "$0";/work/main/build/ci/bin/11_compute_particles
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: the address-space limit (ulimit -v) is 292 MiB; the chapters need at least 1024 MiB, about 830 MiB of which the Vulkan driver, its compiler and the validation layer reserve before the first frame

</system-out>
	</testcase>
	<testcase name="10_pbr_address_space_350000kb" classname="10_pbr_address_space_350000kb" time="0.213354" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 350000 &amp;&amp; exec "$0" --headless --validation strict --scene "$1";/work/main/build/ci/bin/10_pbr;/work/main/assets/scenes/environment.json
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: the address-space limit (ulimit -v) is 341 MiB; the chapters need at least 1024 MiB, about 830 MiB of which the Vulkan driver, its compiler and the validation layer reserve before the first frame

</system-out>
	</testcase>
	<testcase name="10_pbr_address_space_450000kb" classname="10_pbr_address_space_450000kb" time="0.211162" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 450000 &amp;&amp; exec "$0" --headless --validation strict --scene "$1";/work/main/build/ci/bin/10_pbr;/work/main/assets/scenes/environment.json
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: the address-space limit (ulimit -v) is 439 MiB; the chapters need at least 1024 MiB, about 830 MiB of which the Vulkan driver, its compiler and the validation layer reserve before the first frame

</system-out>
	</testcase>
	<testcase name="10_pbr_address_space_550000kb" classname="10_pbr_address_space_550000kb" time="0.209711" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 550000 &amp;&amp; exec "$0" --headless --validation strict --scene "$1";/work/main/build/ci/bin/10_pbr;/work/main/assets/scenes/environment.json
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: the address-space limit (ulimit -v) is 537 MiB; the chapters need at least 1024 MiB, about 830 MiB of which the Vulkan driver, its compiler and the validation layer reserve before the first frame

</system-out>
	</testcase>
	<testcase name="10_pbr_address_space_1100mb" classname="10_pbr_address_space_1100mb" time="1.09462" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 1100000 &amp;&amp; exec "$0" --headless --validation strict --size 64x48 --frames 2 --scene "$1";/work/main/build/ci/bin/10_pbr;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 14.2 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.548 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 237.9 ms
frames rendered: 2

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_compute_particles_address_space_1100mb" classname="11_compute_particles_address_space_1100mb" time="0.920165" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: bash;-c;ulimit -v 1100000 &amp;&amp; exec "$0" --headless --validation strict --size 64x48 --frames 2 --scene "$1";/work/main/build/ci/bin/11_compute_particles;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
particles: 0 from 0 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  no particles: no update, no draw
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 13.6 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.548 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 117.5 ms
frames rendered: 2

---- stderr:

</system-out>
	</testcase>
	<testcase name="numerics_harness" classname="numerics_harness" time="19.6192" status="run">
		<properties>
			<property name="cmake_labels" value="numerics"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/numerics;--validation;strict;--albedo;/work/main/build/ci/tests/out/albedo.csv;--report;/work/main/build/ci/tests/out/numerics.md;--json;/work/main/build/ci/tests/out/numerics.json
---- exit: 0
---- stdout:
numerics on NVIDIA H100 80GB HBM3 (NVIDIA 580.178.04)
float controls (fp32): SignedZeroInfNanPreserve offered, DenormPreserve not offered, DenormFlushToZero not offered
fp16: shaderFloat16 offered; float controls: SignedZeroInfNanPreserve offered, DenormPreserve offered, DenormFlushToZero not offered
coverage: distinct values per input: N.x 1012080 N.y 1011919 N.z 1021761 V.x 1012045 V.y 1012149 V.z 1011997 light.x 1021100 light.y 1021049 light.z 1021101 base.r 1039123 base.g 1039098 base.b 1039165 roughness 1016822 metallic 1016785 intensity 1000005; reference not 0 for 66.3% of the inputs
1088956 inputs in 9 families: 0 non-finite outputs of ours, 0 not black for a NaN or infinite input, 0 outside the precision bound in some channel (worst: 1 of the bound), 0 falloff...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="numerics_planted_bugs" classname="numerics_planted_bugs" time="81.962" status="run">
		<properties>
			<property name="cmake_labels" value="numerics"/>
		</properties>
		<system-out>ok   k = r^2 / 2 (the image-based k) for analytic lights: exit 1; 701039 GPU values outside the precision bound
ok   a Schlick exponent of 4: exit 1; 616130 GPU values outside the precision bound
ok   F0 = 0.05 for dielectrics: exit 1; 693415 GPU values outside the precision bound
ok   the diffuse term without (1 - F): exit 1; 694004 GPU values outside the precision bound
ok   a constant error of 0.05%: exit 1; 696522 GPU values outside the precision bound
ok   no guard against a NaN input: exit 1; 2865 outputs not black for a NaN or infinite input
ok   D reassociated into a2 / (pi d d), d d flushed: exit 1; 4417 fp16 values outside the fp16 bound
ok   the fp16 path evaluated in fp32 on fp16-rounded inputs: exit 1; 4571 fp16 values outside the fp16 bound; 2158482 fp16 results are not fp16 values: the fp16 path computed in float; fp16 with float's floors gave no NaN or Inf: the fp16 floors are not being tested
ok   Reinhard without its cap, on a device that divides through the reciprocal: exit 1; the colour fu...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="nan_guard" classname="nan_guard" time="0.78027" status="run">
		<properties>
			<property name="cmake_labels" value="numerics"/>
		</properties>
		<system-out>99 calls of min, max, clamp, step and smoothstep in 29 files: 68 proven not NaN, 19 on annotated lines, 12 pending, 0 unguarded
26 annotations, each with its reason (22 nan-safe, 4 nan-unguarded); 12 pending entries in nan_guard_pending.txt
0 unguarded, 0 stale, 0 malformed: PASS
</system-out>
	</testcase>
	<testcase name="nan_guard_can_fail" classname="nan_guard_can_fail" time="13.2906" status="run">
		<properties>
			<property name="cmake_labels" value="numerics"/>
		</properties>
		<system-out>caught: srgbEncode without finiteOr:
  UNGUARDED shaders/include/colour.glsl:14: clamp(linear, 0.0, 1.0): argument 1 `linear` may be NaN: member `s.params` of storage buffer `samples` (shaders/numerics.comp)
caught: the tone map's finiteOr after the exposure removed:
  UNGUARDED shaders/tonemap.frag:38: clamp(linear, vec3(0.0), vec3(1.0)): argument 1 `linear` may be NaN: member `push.exposure` of uniform `push` (shaders/tonemap.frag)
caught: acesFilmic's cap raised to 1e30, where its squares overflow and inf / inf is NaN:
  UNGUARDED shaders/include/colour.glsl:42: clamp(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0): argument 1 `c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14)` may be NaN: inf / inf possible in `c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14)` (shaders/include/colour.glsl:42)
caught: PBR Neutral without its return for a dark peak (newPeak / peak is then 0 / 0):
  UNGUARDED shaders/include/colour.glsl:181: clamp(mix(c, vec3(newPeak), g), vec3(0.0), vec3(1.0)): ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_ibl_reference_self_check" classname="10_ibl_reference_self_check" time="4.41613" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/ibl_reference;--self-check
---- exit: 0
---- stdout:
lobe normalization at alpha 0.050: 3.9034767, expected 3.9034767 within 3.9e-06
lobe normalization at alpha 0.090: 3.7605984, expected 3.7605984 within 3.8e-06
lobe normalization at alpha 0.500: 2.0754107, expected 2.0754107 within 2.1e-06
lobe normalization at alpha 0.950: 1.0696814, expected 1.0696814 within 1.1e-06
lobe normalization at alpha 0.999: 1.0013345, expected 1.0013345 within 1.0e-06
lobe normalization at alpha 1.000: 1.0000000, expected 1.0000000 within 1.0e-06
constant L: E at r 0.1 n.v 0.05: 0.9995676, expected 1.0000000 within 2.8e-03
constant L: P at r 0.1 n.v 0.05: 1.0001876, expected 1.0000000 within 2.1e-03
A + B at r 0.1 n.v 0.05: 0.8340323, expected 0.8325384 within 9.7e-03
constant L: E at r 0.1 n.v 0.50: 0.9995829, expected 1.0000000 within 2.8e-03
constant L: P at r 0.1 n.v 0.50: 1.0001876, expected 1.0000000 within 2.1e-03
A + B at r 0.1 n.v 0.50: 0.9899971, expected 0.9899282 within 4.8e-04...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_ibl_reference_refuses_lights" classname="10_ibl_reference_refuses_lights" time="0.227948" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/ibl_reference;/work/main/assets/scenes/default.json;8x8;2;/work/main/build/ci/tests/out/ibl_a.pfm;/work/main/build/ci/tests/out/ibl_b.pfm
---- exit: 1
---- stdout:

---- stderr:
ibl_reference: /work/main/assets/scenes/default.json: the scene has lights; this reference is the environment's alone

</system-out>
	</testcase>
	<testcase name="10_pbr_reference" classname="10_pbr_reference" time="1.45485" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_reference;--hdr-format;rgba32f;--check;--tolerance;3e-5;--lavapipe-subpixel-bits;12
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
2 pipeline(s) built for 2 variant(s) of the plan in 298.6 ms
wrote /work/main/build/ci/tests/out/10_reference.pfm
wrote /work/main/build/ci/tests/out/10_reference.png
frames rendered: 1
compared 244 pixels, 190 of them textured (skipped: 76 at edges, 59 on non-uniform texels, 1200 ill-conditioned); largest relative error 8.59e-06, tolerance 3e-05
reference ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_reference_planted" classname="10_pbr_reference_planted" time="2.98158" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>ok   a Schlick exponent of 4: exit 1; compared 244 pixels, 190 of them textured (skipped: 76 at edges, 59 on non-uniform texels, 1200 ill-conditioned); largest relative error 0.000179, tolerance 3e-05; FAIL: 9 channel(s) outside the tolerance
     with --tolerance 1e-3 alone: exit 0; compared 1310 pixels, 193 of them textured (skipped: 76 at edges, 59 on non-uniform texels, 134 ill-conditioned); largest relative error 0.000565, tolerance 0.001; reference ok
ok   nothing planted: exit 0; compared 244 pixels, 190 of them textured (skipped: 76 at edges, 59 on non-uniform texels, 1200 ill-conditioned); largest relative error 8.59e-06, tolerance 3e-05; reference ok
1 of 1 planted bugs caught; the copy without one passes
</system-out>
	</testcase>
	<testcase name="10_pbr_furnace" classname="10_pbr_furnace" time="3.51786" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/furnace.json;/work/main/build/ci/tests/out/10_furnace;--hdr-format;rgba32f;--check;--furnace;1
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/furnace.json: 5 objects, 1 meshes (3968 triangles), 5 materials, 0 images, 0 lights, a constant environment
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
environment light: 1x1, maps built in 8.8 ms; GPU ms: irradiance 0.031 (64 samples), BRDF table 0.038 (256), prefiltered 0.496 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 49.2 ms
wrote /work/main/build/ci/tests/out/10_furnace.pfm
wrote /work/main/build/ci/tests/out/10_furnace.png
frames rendered: 1
roughness 0.00 metallic 1.00: mean 0.9979 min 0.9122 max 1.0000 of 1 (924 pixels); the directional albedo in double: mean 0.9980, the largest shortfall 0.0104
roughness 0.25 metallic 1.00: mean 0.9485 min 0.6378 max 0.9974 of 1 (874 pixels)...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_furnace_too_dark" classname="10_pbr_furnace_too_dark" time="3.49545" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/furnace.json;/work/main/build/ci/tests/out/10_furnace_dark;--hdr-format;rgba32f;--lut-samples;4;--check;--furnace;1
---- exit: 1
---- stdout:
scene /work/main/tests/data/scenes/furnace.json: 5 objects, 1 meshes (3968 triangles), 5 materials, 0 images, 0 lights, a constant environment
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
environment light: 1x1, maps built in 9.4 ms; GPU ms: irradiance 0.032 (64 samples), BRDF table 0.012 (4), prefiltered 0.495 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 49.9 ms
wrote /work/main/build/ci/tests/out/10_furnace_dark.pfm
wrote /work/main/build/ci/tests/out/10_furnace_dark.png
frames rendered: 1
roughness 0.00 metallic 1.00: mean 0.9979 min 0.9149 max 1.0000 of 1 (924 pixels); the directional albedo in double: mean 0.9980, the largest shortfall 0.0077
roughness 0.25 metallic 1.00: mean 0.9513 min 0.4493...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_reference_fp16" classname="10_pbr_reference_fp16" time="1.16639" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_reference16;--check;--tolerance;2e-3
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
2 pipeline(s) built for 2 variant(s) of the plan in 104.5 ms
wrote /work/main/build/ci/tests/out/10_reference16.pfm
wrote /work/main/build/ci/tests/out/10_reference16.png
frames rendered: 1
compared 1407 pixels, 193 of them textured (skipped: 76 at edges, 59 on non-uniform texels, 37 ill-conditioned); largest relative error 0.00138, tolerance 0.002
reference ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_tonemap_reference_self_check" classname="10_tonemap_reference_self_check" time="0.211077" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/tonemap_reference;--self-check
---- exit: 0
---- stdout:
RRT: 18% grey to 4.8 (the spline's middle point)           4.800000 (expected 4.800000 +- 1e-09)
RRT: grey stays grey (green - red)                         -0.000000 (expected 0.000000 +- 1e-12)
ODT tone scale: 4.8 to 4.8 nits (its middle point)         4.800000 (expected 4.800000 +- 1e-09)
RRT + ODT: 18% grey to sRGB code value                     0.355954 (expected 0.355954 +- 2e-06)
RRT + ODT: grey stays grey (blue - red)                    0.000000 (expected 0.000000 +- 1e-09)
Rec. 709 white to ACES white (red - blue)                  -0.000000 (expected 0.000000 +- 1e-09)
Rec. 709 white keeps its luminance in ACES                 1.000000 (expected 1.000000 +- 1e-09)
self-check ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_filmic" classname="10_pbr_tonemap_filmic" time="0.779389" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_tonemap_filmic;1.5;aces;--against;filmic;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
2 pipeline(s) built for 2 variant(s) of the plan in 110.7 ms
wrote /work/main/build/ci/tests/out/10_tonemap_filmic.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_filmic.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_filmic.png against filmic in double: RMSE 0.00059 in code values, largest difference 0.60 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_fitted" classname="10_pbr_tonemap_fitted" time="0.806735" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_tonemap_fitted;1.5;aces-fitted;--against;fitted;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
2 pipeline(s) built for 2 variant(s) of the plan in 109.3 ms
wrote /work/main/build/ci/tests/out/10_tonemap_fitted.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_fitted.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_fitted.png against fitted in double: RMSE 0.00059 in code values, largest difference 0.60 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_aces_reference" classname="10_pbr_tonemap_aces_reference" time="0.95566" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_tonemap_reference;1.5;aces-reference;--against;aces;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
environment light: 256x128, maps built in 13.9 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 101.5 ms
wrote /work/main/build/ci/tests/out/10_tonemap_reference.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_reference.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_reference.png against aces in double: RMSE 0.00105 in code values, largest difference 0.60 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_aces_reference_sun" classname="10_pbr_tonemap_aces_reference_sun" time="0.7884" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/hard/sun_fp16.json;/work/main/build/ci/tests/out/10_tonemap_sun;1.0;aces-reference;--against;aces;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/sun_fp16.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 84.3 ms
wrote /work/main/build/ci/tests/out/10_tonemap_sun.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_sun.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_sun.png against aces in double: RMSE 0.00000 in code values, largest difference 0.00 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_tonemap_reference_published" classname="10_tonemap_reference_published" time="0.210509" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/tonemap_reference;--published;/work/main/tests/data/aces_published.csv
---- exit: 0
---- stdout:
35 published values (/work/main/tests/data/aces_published.csv): 0 outside their tolerance; the largest difference is 0.13 of its tolerance

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_reinhard_reference" classname="10_pbr_tonemap_reinhard_reference" time="0.871484" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_tonemap_reinhard_ref;1.5;reinhard;--against;reinhard;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
environment light: 256x128, maps built in 14.1 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 102.1 ms
wrote /work/main/build/ci/tests/out/10_tonemap_reinhard_ref.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_reinhard_ref.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_reinhard_ref.png against reinhard in double: RMSE 0.00131 in code values, largest difference 0.60 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_neutral_reference" classname="10_pbr_tonemap_neutral_reference" time="0.866113" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_tonemap_neutral_ref;1.5;neutral;--against;neutral;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
environment light: 256x128, maps built in 14.5 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 101.9 ms
wrote /work/main/build/ci/tests/out/10_tonemap_neutral_ref.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_neutral_ref.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_neutral_ref.png against neutral in double: RMSE 0.00116 in code values, largest difference 0.59 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_none_reference" classname="10_pbr_tonemap_none_reference" time="0.810196" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_tonemap_none_ref;1.5;none;--against;clamp;--max-step;1
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
environment light: 256x128, maps built in 12.8 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 102.1 ms
wrote /work/main/build/ci/tests/out/10_tonemap_none_ref.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_none_ref.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_none_ref.png against clamp in double: RMSE 0.00110 in code values, largest difference 0.60 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_fitted_near_aces" classname="10_pbr_tonemap_fitted_near_aces" time="0.841299" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_tonemap.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/tonemap_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_tonemap_aces;1.5;aces-fitted;--against;aces;--max-step;14
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
environment light: 256x128, maps built in 13.0 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 99.5 ms
wrote /work/main/build/ci/tests/out/10_tonemap_aces.pfm
wrote /work/main/build/ci/tests/out/10_tonemap_aces.png
frames rendered: 1
/work/main/build/ci/tests/out/10_tonemap_aces.png against aces in double: RMSE 0.00585 in code values, largest difference 11.47 steps of 1/255

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_msaa" classname="10_pbr_msaa" time="0.748114" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;320x180;--msaa;4;--output;/work/main/build/ci/tests/out/10_msaa.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 320x180, headless
2 pipeline(s) built for 2 variant(s) of the plan in 110.9 ms
wrote /work/main/build/ci/tests/out/10_msaa.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_msaa_changes_edges" classname="10_pbr_msaa_changes_edges" time="0.211714" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;differ;/work/main/build/ci/tests/out/10_msaa.png;/work/main/build/ci/tests/out/10_default.png;0;0.01
---- exit: 0
---- stdout:
differ: 4060 of 57600 pixels differ by more than 0 (at least 576 wanted)

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_msaa_keeps_interiors" classname="10_pbr_msaa_keeps_interiors" time="0.206334" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;compare;/work/main/build/ci/tests/out/10_msaa.png;/work/main/build/ci/tests/out/10_default.png;2;0.05
---- exit: 0
---- stdout:
compare: 1685 of 57600 pixels differ by more than 2 (budget 2880), worst 155

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_default" classname="10_pbr_default" time="0.743971" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;320x180;--output;/work/main/build/ci/tests/out/10_default.png;--output-float;/work/main/build/ci/tests/out/10_default.pfm
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 320x180, headless
2 pipeline(s) built for 2 variant(s) of the plan in 107.1 ms
wrote /work/main/build/ci/tests/out/10_default.pfm
wrote /work/main/build/ci/tests/out/10_default.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_default_finite" classname="10_pbr_default_finite" time="0.209226" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/pbr_reference;--finite;/work/main/build/ci/tests/out/10_default.pfm;1e3
---- exit: 0
---- stdout:
320x180 pixels, 0 channel(s) not finite or negative, largest luminance 8.87799 (bound 1000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_model_gltf" classname="10_pbr_model_gltf" time="0.663152" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--model;/work/main/assets/models/panel.gltf
---- exit: 0
---- stdout:
scene /work/main/assets/models/panel.gltf: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
1 pipeline(s) built for 1 variant(s) of the plan in 55.7 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_panel_gltf" classname="10_pbr_panel_gltf" time="0.664619" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--model;/work/main/assets/models/panel.gltf;--output;/work/main/build/ci/tests/out/10_panel_gltf.png
---- exit: 0
---- stdout:
scene /work/main/assets/models/panel.gltf: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
1 pipeline(s) built for 1 variant(s) of the plan in 57.0 ms
wrote /work/main/build/ci/tests/out/10_panel_gltf.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_panel_glb" classname="10_pbr_panel_glb" time="0.685499" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--model;/work/main/assets/models/panel.glb;--output;/work/main/build/ci/tests/out/10_panel_glb.png
---- exit: 0
---- stdout:
scene /work/main/assets/models/panel.glb: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
1 pipeline(s) built for 1 variant(s) of the plan in 57.5 ms
wrote /work/main/build/ci/tests/out/10_panel_glb.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_glb_equals_gltf" classname="10_pbr_glb_equals_gltf" time="0.204517" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;compare;/work/main/build/ci/tests/out/10_panel_gltf.png;/work/main/build/ci/tests/out/10_panel_glb.png;0;0
---- exit: 0
---- stdout:
compare: 0 of 19200 pixels differ by more than 0 (budget 0), worst 0

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_model_obj" classname="10_pbr_model_obj" time="0.768094" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--model;/work/main/assets/models/torus.obj
---- exit: 0
---- stdout:
scene /work/main/assets/models/torus.obj: 1 objects, 1 meshes (1024 triangles), 1 materials, 1 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
1 pipeline(s) built for 1 variant(s) of the plan in 140.4 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_none" classname="10_pbr_tonemap_none" time="0.730575" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--tonemap;none;--output;/work/main/build/ci/tests/out/10_tonemap_none.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
2 pipeline(s) built for 2 variant(s) of the plan in 106.0 ms
wrote /work/main/build/ci/tests/out/10_tonemap_none.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_reinhard" classname="10_pbr_tonemap_reinhard" time="0.729774" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--tonemap;reinhard;--output;/work/main/build/ci/tests/out/10_tonemap_reinhard.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
2 pipeline(s) built for 2 variant(s) of the plan in 106.2 ms
wrote /work/main/build/ci/tests/out/10_tonemap_reinhard.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_aces" classname="10_pbr_tonemap_aces" time="0.720615" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--tonemap;aces;--output;/work/main/build/ci/tests/out/10_tonemap_aces.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
2 pipeline(s) built for 2 variant(s) of the plan in 107.5 ms
wrote /work/main/build/ci/tests/out/10_tonemap_aces.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_tonemap_neutral" classname="10_pbr_tonemap_neutral" time="0.720764" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--tonemap;neutral;--output;/work/main/build/ci/tests/out/10_tonemap_neutral.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
2 pipeline(s) built for 2 variant(s) of the plan in 106.6 ms
wrote /work/main/build/ci/tests/out/10_tonemap_neutral.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_tonemap" classname="10_pbr_bad_tonemap" time="0.210886" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--tonemap;filmic
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: unknown tone map "filmic" (none, reinhard, aces, aces-fitted, aces-reference or neutral)

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_hdr_format" classname="10_pbr_bad_hdr_format" time="0.213381" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--hdr-format;rgb8
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --hdr-format expects rgba16f or rgba32f, got 'rgb8'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt SECONDS  ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_msaa" classname="10_pbr_bad_msaa" time="0.584584" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--msaa;3
---- exit: 2
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 800x600, headless

---- stderr:
10_pbr: error: --msaa 3: NVIDIA H100 80GB HBM3 offers 1,2,4,8 samples

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         w...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_scene_and_model" classname="10_pbr_scene_and_model" time="0.20604" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--scene;a.json;--model;b.obj
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --scene and --model exclude each other

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt SECONDS    ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_environment" classname="10_pbr_environment" time="0.689787" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x90;--scene;/work/main/tests/data/scenes/furnace.json;--irradiance-samples;64;--prefilter-samples;64;--lut-samples;64
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/furnace.json: 5 objects, 1 meshes (3968 triangles), 5 materials, 0 images, 0 lights, a constant environment
10_pbr on NVIDIA H100 80GB HBM3, 160x90, headless
environment light: 1x1, maps built in 8.2 ms; GPU ms: irradiance 0.031 (64 samples), BRDF table 0.018 (64), prefiltered 0.168 (64)
1 pipeline(s) built for 1 variant(s) of the plan in 49.1 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_million_lights" classname="10_pbr_bad_million_lights" time="2.0565" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/million_lights.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/out/10_million_lights.json;--headless;--validation;strict;--size;64x48;--output;/work/main/build/ci/tests/out/10_million.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/build/ci/tests/out/10_million_lights.json: lights: 1000000 lights; at most 1024 are supported

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_environment" classname="10_pbr_bad_environment" time="0.577693" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_environment.json
---- exit: 1
---- stdout:
scene /work/main/tests/data/scenes/bad_environment.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 64x48, headless

---- stderr:
10_pbr: error: environment /work/main/tests/data/truncated_rle.hdr: truncated: the header declares 8x1, which needs at least 12 bytes of pixels, and the file has 5

</system-out>
	</testcase>
	<testcase name="10_pbr_unknown_key_warns" classname="10_pbr_unknown_key_warns" time="0.686517" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/warn_unknown_key.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/warn_unknown_key.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 77.6 ms
frames rendered: 1

---- stderr:
warning: scene /work/main/tests/data/scenes/warn_unknown_key.json: objects[0]: unknown key "colour" ignored

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_syntax" classname="10_pbr_bad_syntax" time="0.209624" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_syntax.json;--output;/work/main/build/ci/tests/out/10_bad_syntax.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_syntax.json: objects[0].shape: parse error at line 3, column 22: syntax error while parsing object key - unexpected '}'; expected string literal

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_unknown_material" classname="10_pbr_bad_unknown_material" time="0.212231" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_unknown_material.json;--output;/work/main/build/ci/tests/out/10_bad_unknown_material.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_unknown_material.json: objects[2].material: unknown material "gold"

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_unknown_shape" classname="10_pbr_bad_unknown_shape" time="0.213878" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_unknown_shape.json;--output;/work/main/build/ci/tests/out/10_bad_unknown_shape.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_unknown_shape.json: objects[0].shape: unknown shape "torus" (sphere, plane or cube)

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_missing_model" classname="10_pbr_bad_missing_model" time="0.213786" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_missing_model.json;--output;/work/main/build/ci/tests/out/10_bad_missing_model.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_missing_model.json: objects[0].model: model /work/main/tests/data/scenes/no_such_model.gltf: no such file

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_missing_texture" classname="10_pbr_bad_missing_texture" time="0.214914" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_missing_texture.json;--output;/work/main/build/ci/tests/out/10_bad_missing_texture.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_missing_texture.json: materials.m.baseColorTexture: image /work/main/tests/data/scenes/no_such_texture.png: no such file

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_negative_roughness" classname="10_pbr_bad_negative_roughness" time="0.208691" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_negative_roughness.json;--output;/work/main/build/ci/tests/out/10_bad_negative_roughness.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_negative_roughness.json: objects[0].material.roughness: must be in [0, 1], got -0.2

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_nan" classname="10_pbr_bad_nan" time="0.205292" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_nan.json;--output;/work/main/build/ci/tests/out/10_bad_nan.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_nan.json: objects[0].position[1]: parse error at line 1, column 50: syntax error while parsing value - invalid literal; last read: '0, N'

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_infinite" classname="10_pbr_bad_infinite" time="0.212189" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_infinite.json;--output;/work/main/build/ci/tests/out/10_bad_infinite.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_infinite.json: objects[0].scale: number overflow parsing '1e999' (line 1, column 43)

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_light_type" classname="10_pbr_bad_light_type" time="0.219941" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_light_type.json;--output;/work/main/build/ci/tests/out/10_bad_light_type.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_light_type.json: lights[0].type: expected point, spot or directional, got "area"

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_zero_scale" classname="10_pbr_bad_zero_scale" time="0.208407" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_zero_scale.json;--output;/work/main/build/ci/tests/out/10_bad_zero_scale.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_zero_scale.json: objects[0].scale: must be in [1e-06, 1e+06], got 0

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_camera" classname="10_pbr_bad_camera" time="0.20874" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_camera.json;--output;/work/main/build/ci/tests/out/10_bad_camera.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_camera.json: camera: position and target are the same point

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_gltf_buffer" classname="10_pbr_bad_gltf_buffer" time="0.211946" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_gltf_buffer.json;--output;/work/main/build/ci/tests/out/10_bad_gltf_buffer.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_gltf_buffer.json: objects[0].model: model /work/main/tests/data/scenes/bad_missing_buffer.gltf: File not found : no_such_buffer.bin

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_gltf_index" classname="10_pbr_bad_gltf_index" time="0.21582" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_gltf_index.json;--output;/work/main/build/ci/tests/out/10_bad_gltf_index.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_gltf_index.json: objects[0].model: model /work/main/tests/data/scenes/bad_index_range.gltf: meshes[0].primitives[0].indices: index 7 at position 2 is out of range (3 vertices)

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_background_kind" classname="10_pbr_bad_background_kind" time="0.211043" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_background_kind.json;--output;/work/main/build/ci/tests/out/10_bad_background_kind.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_background_kind.json: background: expected "environment", "color" or [r, g, b], got "sky"

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_background_no_environment" classname="10_pbr_bad_background_no_environment" time="0.209386" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_background_no_environment.json;--output;/work/main/build/ci/tests/out/10_bad_background_no_environment.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_background_no_environment.json: background: "environment" needs the scene's "environment", and it has none

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_background_colour" classname="10_pbr_bad_background_colour" time="0.213298" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_background_colour.json;--output;/work/main/build/ci/tests/out/10_bad_background_colour.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_background_colour.json: background: expected an array of 3 numbers, got an array of 2 element(s)

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_background_negative" classname="10_pbr_bad_background_negative" time="0.206563" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/bad_background_negative.json;--output;/work/main/build/ci/tests/out/10_bad_background_negative.png
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: scene /work/main/tests/data/scenes/bad_background_negative.json: background[1]: must be in [0, 1e+06], got -1

</system-out>
	</testcase>
	<testcase name="10_pbr_model_bad_skin" classname="10_pbr_model_bad_skin" time="0.212439" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--model;/work/main/tests/data/scenes/bad_skin.gltf
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: model /work/main/tests/data/scenes/bad_skin.gltf: skins: skinned meshes are not supported (1 skins)

</system-out>
	</testcase>
	<testcase name="10_pbr_model_bad_morph" classname="10_pbr_model_bad_morph" time="0.212562" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--model;/work/main/tests/data/scenes/bad_morph.gltf
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: model /work/main/tests/data/scenes/bad_morph.gltf: meshes[0].primitives[0]: morph targets are not supported

</system-out>
	</testcase>
	<testcase name="10_pbr_model_bad_required_extension" classname="10_pbr_model_bad_required_extension" time="0.21" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--model;/work/main/tests/data/scenes/bad_required_extension.gltf
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: model /work/main/tests/data/scenes/bad_required_extension.gltf: extensionsRequired: the extension KHR_draco_mesh_compression is required and this chapter does not support it

</system-out>
	</testcase>
	<testcase name="10_pbr_model_bad_accessor_count" classname="10_pbr_model_bad_accessor_count" time="0.210927" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--model;/work/main/tests/data/scenes/bad_accessor_count.gltf
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: model /work/main/tests/data/scenes/bad_accessor_count.gltf: accessors[0]: 300 elements from offset 0 run past the end of its buffer view

</system-out>
	</testcase>
	<testcase name="10_pbr_model_bad_index_range" classname="10_pbr_model_bad_index_range" time="0.210643" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--model;/work/main/tests/data/scenes/bad_index_range.gltf
---- exit: 1
---- stdout:

---- stderr:
10_pbr: error: model /work/main/tests/data/scenes/bad_index_range.gltf: meshes[0].primitives[0].indices: index 7 at position 2 is out of range (3 vertices)

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_grazing_rgba16f" classname="10_pbr_hard_grazing_rgba16f" time="0.743496" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/grazing.json;/work/main/build/ci/tests/out/10_hard_grazing_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/grazing.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 97.8 ms
wrote /work/main/build/ci/tests/out/10_hard_grazing_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_grazing_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.927246 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_grazing_rgba32f" classname="10_pbr_hard_grazing_rgba32f" time="0.671183" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/grazing.json;/work/main/build/ci/tests/out/10_hard_grazing_rgba32f;1e5;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/grazing.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 53.0 ms
wrote /work/main/build/ci/tests/out/10_hard_grazing_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_grazing_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.927526 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_light_on_surface_rgba16f" classname="10_pbr_hard_light_on_surface_rgba16f" time="0.710859" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/light_on_surface.json;/work/main/build/ci/tests/out/10_hard_light_on_surface_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/light_on_surface.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 88.4 ms
wrote /work/main/build/ci/tests/out/10_hard_light_on_surface_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_light_on_surface_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 230.5 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_light_on_surface_rgba32f" classname="10_pbr_hard_light_on_surface_rgba32f" time="0.660547" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/light_on_surface.json;/work/main/build/ci/tests/out/10_hard_light_on_surface_rgba32f;1e5;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/light_on_surface.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 52.4 ms
wrote /work/main/build/ci/tests/out/10_hard_light_on_surface_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_light_on_surface_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 230.599 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_mirror_highlight_rgba16f" classname="10_pbr_hard_mirror_highlight_rgba16f" time="0.67184" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 50.5 ms
wrote /work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 65504 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_mirror_highlight_rgba32f" classname="10_pbr_hard_mirror_highlight_rgba32f" time="0.685673" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba32f;1e5;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 50.9 ms
wrote /work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_mirror_highlight_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 77624.7 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_sun_fp16_rgba16f" classname="10_pbr_hard_sun_fp16_rgba16f" time="0.672562" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/sun_fp16.json;/work/main/build/ci/tests/out/10_hard_sun_fp16_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/sun_fp16.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 50.1 ms
wrote /work/main/build/ci/tests/out/10_hard_sun_fp16_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_sun_fp16_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 65504 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_sun_fp16_rgba32f" classname="10_pbr_hard_sun_fp16_rgba32f" time="0.683396" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/sun_fp16.json;/work/main/build/ci/tests/out/10_hard_sun_fp16_rgba32f;1e10;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/sun_fp16.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 52.1 ms
wrote /work/main/build/ci/tests/out/10_hard_sun_fp16_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_sun_fp16_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 379705 (bound 1e+10)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_normal_away_rgba16f" classname="10_pbr_hard_normal_away_rgba16f" time="0.783573" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/normal_away.json;/work/main/build/ci/tests/out/10_hard_normal_away_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/normal_away.json: 1 objects, 1 meshes (2 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 143.6 ms
wrote /work/main/build/ci/tests/out/10_hard_normal_away_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_normal_away_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 1.4248 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_normal_away_rgba32f" classname="10_pbr_hard_normal_away_rgba32f" time="0.682988" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/normal_away.json;/work/main/build/ci/tests/out/10_hard_normal_away_rgba32f;1e5;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/normal_away.json: 1 objects, 1 meshes (2 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 54.3 ms
wrote /work/main/build/ci/tests/out/10_hard_normal_away_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_normal_away_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 1.42572 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_degenerate_rgba16f" classname="10_pbr_hard_degenerate_rgba16f" time="0.683782" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/degenerate.json;/work/main/build/ci/tests/out/10_hard_degenerate_rgba16f;65504;--hdr-format;rgba16f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/degenerate.json: 1 objects, 1 meshes (3 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 54.2 ms
wrote /work/main/build/ci/tests/out/10_hard_degenerate_rgba16f.pfm
wrote /work/main/build/ci/tests/out/10_hard_degenerate_rgba16f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.91748 (bound 65504)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_degenerate_rgba32f" classname="10_pbr_hard_degenerate_rgba32f" time="0.681532" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/degenerate.json;/work/main/build/ci/tests/out/10_hard_degenerate_rgba32f;1e5;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/degenerate.json: 1 objects, 1 meshes (3 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 54.7 ms
wrote /work/main/build/ci/tests/out/10_hard_degenerate_rgba32f.pfm
wrote /work/main/build/ci/tests/out/10_hard_degenerate_rgba32f.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.917911 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_hard_mirror_highlight_guide" classname="10_pbr_hard_mirror_highlight_guide" time="0.705653" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_hard_guide;1e5;--hdr-format;rgba32f;--brdf;guide
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 75.8 ms
wrote /work/main/build/ci/tests/out/10_hard_guide.pfm
wrote /work/main/build/ci/tests/out/10_hard_guide.png
frames rendered: 1
321x181 pixels, 3 channel(s) not finite or negative, largest luminance 0 (bound 100000)
render_finite: not finite, as expected

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_gltf_panel" classname="10_pbr_gltf_panel" time="0.778483" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/panel.json;/work/main/build/ci/tests/out/10_panel;--hdr-format;rgba32f
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/panel.json: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
1 pipeline(s) built for 1 variant(s) of the plan in 106.9 ms
wrote /work/main/build/ci/tests/out/10_panel.pfm
wrote /work/main/build/ci/tests/out/10_panel.png
frames rendered: 1
compared 702 pixels, 702 of them textured (skipped: 31 at edges, 228 on non-uniform texels, 0 ill-conditioned); largest relative error 0, tolerance 0.001
reference ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_gltf_panel_no_basecolor_fails" classname="10_pbr_gltf_panel_no_basecolor_fails" time="0.816119" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/panel_no_basecolor.json;/work/main/build/ci/tests/out/10_panel_no_basecolor;--hdr-format;rgba32f;--check;--expect;/work/main/tests/data/scenes/panel.json
---- exit: 1
---- stdout:
scene /work/main/tests/data/scenes/panel_no_basecolor.json: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
1 pipeline(s) built for 1 variant(s) of the plan in 149.6 ms
wrote /work/main/build/ci/tests/out/10_panel_no_basecolor.pfm
wrote /work/main/build/ci/tests/out/10_panel_no_basecolor.png
frames rendered: 1
pixel (153, 45) objects[0] channel 0: GPU 0.6251374, reference 0.3621429 (relative error 0.714)
pixel (153, 45) objects[0] channel 1: GPU 0.6251374, reference 0.01575622 (relative error 38.6)
pixel (153, 45) objects[0] channel 2: GPU 0.6251374, reference 0.01575622 (relative error 38.6)
pixe...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_gltf_panel_no_mr_fails" classname="10_pbr_gltf_panel_no_mr_fails" time="0.837093" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/panel_no_mr.json;/work/main/build/ci/tests/out/10_panel_no_mr;--hdr-format;rgba32f;--check;--expect;/work/main/tests/data/scenes/panel.json
---- exit: 1
---- stdout:
scene /work/main/tests/data/scenes/panel_no_mr.json: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
1 pipeline(s) built for 1 variant(s) of the plan in 149.6 ms
wrote /work/main/build/ci/tests/out/10_panel_no_mr.pfm
wrote /work/main/build/ci/tests/out/10_panel_no_mr.png
frames rendered: 1
pixel (153, 45) objects[0] channel 0: GPU 0.1118356, reference 0.3621429 (relative error 0.674)
pixel (153, 45) objects[0] channel 1: GPU 0.00410883, reference 0.01575622 (relative error 0.675)
pixel (153, 45) objects[0] channel 2: GPU 0.00410883, reference 0.01575622 (relative error 0.675)
pixel (159, 45) objects[0] channel ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_gltf_panel_no_normal_fails" classname="10_pbr_gltf_panel_no_normal_fails" time="0.826126" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_and_check.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/panel_no_normal.json;/work/main/build/ci/tests/out/10_panel_no_normal;--hdr-format;rgba32f;--check;--expect;/work/main/tests/data/scenes/panel.json
---- exit: 1
---- stdout:
scene /work/main/tests/data/scenes/panel_no_normal.json: 1 objects, 1 meshes (2 triangles), 1 materials, 3 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 480x270, headless
1 pipeline(s) built for 1 variant(s) of the plan in 133.1 ms
wrote /work/main/build/ci/tests/out/10_panel_no_normal.pfm
wrote /work/main/build/ci/tests/out/10_panel_no_normal.png
frames rendered: 1
pixel (255, 45) objects[0] channel 0: GPU 0.07131276, reference 0.03653393 (relative error 0.94)
pixel (255, 45) objects[0] channel 1: GPU 0.4839009, reference 0.4794282 (relative error 0.00191)
pixel (255, 45) objects[0] channel 2: GPU 0.07131276, reference 0.03653393 (relative error 0.94)
pixel (261, 45)...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_print_plan" classname="10_pbr_print_plan" time="0.338266" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--print-plan
---- exit: 0
---- stdout:
plan: 2 variant(s)
  every draw: 2 point light(s) (lights[1], lights[2]), 1 spot light(s) (lights[3]), 1 directional light(s) (lights[0]), ambient light (ambient); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 392 instructions
    asked for by 25: objects[0] sphere m0.00 r0.05 (material sphere m0.00 r0.05), objects[1] sphere m0.00 r0.29 (material sphere m0.00 r0.29), objects[2] sphere m0.00 r0.53 (material sphere m0.00 r0.53), objects[3] sphere m0.00 r0.76 (material sphere m0.00 r0.76), objects[4] sphere m0.00 r1.00 (material sphere m0.00 r1.00), objects[5] sphere m0.25 r0.05 (material sphere m0.25 r0.05), objects[6] sphere m0.25 r0.29 (material sphere m0.25 r0.29), objects[7] sphere m0.25 r0.53 (material sphere m0.25 r0.53), objects[8] sphere m0.25 r0.76 (material sphere m0.25 r0.76), objects[9] sphere m0.25 r1.00 (material sphere m0.25 r1.00), objects[10] sphere m0.50 r0.05 (materi...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_shared_variant" classname="10_pbr_shared_variant" time="0.750096" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 64x48, headless
2 pipeline(s) built for 2 variant(s) of the plan in 106.9 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_shared_variant_double_sided" classname="10_pbr_shared_variant_double_sided" time="0.843759" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/scenes/plan_double_sided.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_double_sided.json: 3 objects, 2 meshes (3970 triangles), 3 materials, 0 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 64x48, headless
2 pipeline(s) built for 2 variant(s) of the plan in 207.6 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_default" classname="10_pbr_uber_equal_scenes_default" time="1.39025" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_uber_scenes_default
---- exit: 0
---- stdout:
2 pipeline(s) built for 2 variant(s) of the plan in 107.7 ms
1 pipeline(s) built for 2 variant(s) of the plan (uber shader) in 172.5 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 8.11e-07 absolute (1.91e-06 of the brightest tenth's least, 0.4250664); the largest difference is 0.00167 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_environment" classname="10_pbr_uber_equal_scenes_environment" time="1.36465" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/environment.json;/work/main/build/ci/tests/out/10_uber_scenes_environment
---- exit: 0
---- stdout:
2 pipeline(s) built for 2 variant(s) of the plan in 101.8 ms
1 pipeline(s) built for 2 variant(s) of the plan (uber shader) in 59.8 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.96e-06 absolute (1.91e-06 of the brightest tenth's least, 1.02533); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_panel" classname="10_pbr_uber_equal_scenes_panel" time="1.216" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/panel.json;/work/main/build/ci/tests/out/10_uber_scenes_panel
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 55.5 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 62.4 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 7.75e-07 absolute (1.91e-06 of the brightest tenth's least, 0.4063435); the largest difference is 0.00173 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_furnace" classname="10_pbr_uber_equal_scenes_furnace" time="1.26151" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/furnace.json;/work/main/build/ci/tests/out/10_uber_scenes_furnace
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 50.4 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 59.3 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.91e-06 absolute (1.91e-06 of the brightest tenth's least, 1); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_effects_environment_only" classname="10_pbr_uber_equal_effects_environment_only" time="1.29556" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/effects/environment_only.json;/work/main/build/ci/tests/out/10_uber_effects_environment_only
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 49.8 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 59.0 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 2.45e-06 absolute (1.91e-06 of the brightest tenth's least, 1.284664); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_effects_one_directional" classname="10_pbr_uber_equal_effects_one_directional" time="1.17656" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/effects/one_directional.json;/work/main/build/ci/tests/out/10_uber_effects_one_directional
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 51.4 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 60.7 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 8.71e-07 absolute (1.91e-06 of the brightest tenth's least, 0.4568844); the largest difference is 0.0232 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_effects_eight_points" classname="10_pbr_uber_equal_effects_eight_points" time="1.21957" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/effects/eight_points.json;/work/main/build/ci/tests/out/10_uber_effects_eight_points
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 93.7 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.2 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 6.89e-07 absolute (1.91e-06 of the brightest tenth's least, 0.3611329); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_effects_textured" classname="10_pbr_uber_equal_effects_textured" time="1.51728" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/effects/textured.json;/work/main/build/ci/tests/out/10_uber_effects_textured
---- exit: 0
---- stdout:
2 pipeline(s) built for 2 variant(s) of the plan in 200.5 ms
1 pipeline(s) built for 2 variant(s) of the plan (uber shader) in 60.1 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.18e-06 absolute (1.91e-06 of the brightest tenth's least, 0.6181769); the largest difference is 0.00184 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_effects_foliage" classname="10_pbr_uber_equal_effects_foliage" time="1.36156" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/effects/foliage.json;/work/main/build/ci/tests/out/10_uber_effects_foliage
---- exit: 0
---- stdout:
2 pipeline(s) built for 2 variant(s) of the plan in 183.8 ms
2 pipeline(s) built for 2 variant(s) of the plan (uber shader) in 122.2 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 9.62e-07 absolute (1.91e-06 of the brightest tenth's least, 0.5041213); the largest difference is 0.00574 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_plan_no_lights" classname="10_pbr_uber_equal_scenes_plan_no_lights" time="1.17401" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/plan_no_lights.json;/work/main/build/ci/tests/out/10_uber_scenes_plan_no_lights
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 66.9 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.3 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 3.05e-07 absolute (1.91e-06 of the brightest tenth's least, 0.16); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_plan_one_directional" classname="10_pbr_uber_equal_scenes_plan_one_directional" time="1.1595" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/plan_one_directional.json;/work/main/build/ci/tests/out/10_uber_scenes_plan_one_directional
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 53.0 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.5 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.34e-06 absolute (1.91e-06 of the brightest tenth's least, 0.6999319); the largest difference is 0.0158 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_plan_textures" classname="10_pbr_uber_equal_scenes_plan_textures" time="1.226" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/plan_textures.json;/work/main/build/ci/tests/out/10_uber_scenes_plan_textures
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 88.4 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.3 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 4.59e-07 absolute (1.91e-06 of the brightest tenth's least, 0.2408623); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_plan_mask" classname="10_pbr_uber_equal_scenes_plan_mask" time="1.23595" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/plan_mask.json;/work/main/build/ci/tests/out/10_uber_scenes_plan_mask
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 88.9 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 59.8 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 4.81e-07 absolute (1.91e-06 of the brightest tenth's least, 0.2520169); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_scenes_plan_double_sided" classname="10_pbr_uber_equal_scenes_plan_double_sided" time="1.32316" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/tests/data/scenes/plan_double_sided.json;/work/main/build/ci/tests/out/10_uber_scenes_plan_double_sided
---- exit: 0
---- stdout:
2 pipeline(s) built for 2 variant(s) of the plan in 107.1 ms
2 pipeline(s) built for 2 variant(s) of the plan (uber shader) in 119.6 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.67e-06 absolute (1.91e-06 of the brightest tenth's least, 0.8780341); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_grazing" classname="10_pbr_uber_equal_hard_grazing" time="1.18734" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/grazing.json;/work/main/build/ci/tests/out/10_uber_hard_grazing
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 53.8 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.9 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.32e-06 absolute (1.91e-06 of the brightest tenth's least, 0.6931642); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_light_on_surface" classname="10_pbr_uber_equal_hard_light_on_surface" time="1.18887" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/light_on_surface.json;/work/main/build/ci/tests/out/10_uber_hard_light_on_surface
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 53.7 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 60.2 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 0.000469 absolute (1.91e-06 of the brightest tenth's least, 245.7984); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_mirror_highlight" classname="10_pbr_uber_equal_hard_mirror_highlight" time="1.22666" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_uber_hard_mirror_highlight
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 53.6 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 61.7 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 7.27e-08 absolute (1.91e-06 of the brightest tenth's least, 0.03809672); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_sun_fp16" classname="10_pbr_uber_equal_hard_sun_fp16" time="1.20184" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/sun_fp16.json;/work/main/build/ci/tests/out/10_uber_hard_sun_fp16
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 51.4 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 60.0 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 0.0418 absolute (1.91e-06 of the brightest tenth's least, 21892.76); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_normal_away" classname="10_pbr_uber_equal_hard_normal_away" time="1.20365" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/normal_away.json;/work/main/build/ci/tests/out/10_uber_hard_normal_away
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 54.9 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 60.4 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 2.02e-06 absolute (1.91e-06 of the brightest tenth's least, 1.057235); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_hard_degenerate" classname="10_pbr_uber_equal_hard_degenerate" time="1.19615" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_equal.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/degenerate.json;/work/main/build/ci/tests/out/10_uber_hard_degenerate
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 57.9 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 59.4 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 1.66e-06 absolute (1.91e-06 of the brightest tenth's least, 0.871291); the largest difference is 0 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_contracted" classname="10_pbr_uber_equal_contracted" time="1.56184" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_contracted.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/bin/glslangValidator;/work/main/shaders;/work/main/build/ci/shaders;/work/main/tests/data/scenes/plan_one_directional.json;/work/main/build/ci/tests/out/10_uber_contracted;480x270
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 53.6 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 147.5 ms
compare: 0 of 129600 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 388800 channels differ by more than 6e-05 relative + 1.33e-06 absolute (1.91e-06 of the brightest tenth's least, 0.6995434); the largest difference is 0.0205 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_contracted_eight_points" classname="10_pbr_uber_equal_contracted_eight_points" time="1.40262" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/uber_contracted.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/imgcheck;/work/main/build/ci/tests/pbr_reference;/bin/glslangValidator;/work/main/shaders;/work/main/build/ci/shaders;/work/main/assets/scenes/effects/eight_points.json;/work/main/build/ci/tests/out/10_uber_contracted_eight;192x108
---- exit: 0
---- stdout:
1 pipeline(s) built for 1 variant(s) of the plan in 51.5 ms
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 72.2 ms
compare: 0 of 20736 pixels differ by more than 1 (budget 0), worst 0
compare: 0 of 62208 channels differ by more than 6e-05 relative + 6.89e-07 absolute (1.91e-06 of the brightest tenth's least, 0.3611329); the largest difference is 0.0405 of its allowance
uber equal

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_uber_equal_relative_only_fails" classname="10_pbr_uber_equal_relative_only_fails" time="0.226234" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/pbr_reference;--compare;/work/main/build/ci/tests/out/10_uber_contracted-specialized.pfm;/work/main/build/ci/tests/out/10_uber_contracted-uber.pfm;2e-5
---- exit: 1
---- stdout:
compare: 24 of 388800 channels differ by more than 2e-05 relative + 0 absolute (0 of the brightest tenth's least, 0.6995434); the largest difference is 37.8 of its allowance

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_quality_low" classname="10_pbr_quality_low" time="0.790685" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--quality;low;--scene;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
environment light: 256x128, maps built in 9.4 ms; GPU ms: irradiance 0.018 (16 samples), BRDF table 0.018 (64), prefiltered 0.182 (64)
2 pipeline(s) built for 2 variant(s) of the plan in 102.5 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_quality_medium" classname="10_pbr_quality_medium" time="0.794966" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--quality;medium;--scene;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
environment light: 256x128, maps built in 13.7 ms; GPU ms: irradiance 0.036 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 103.1 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_quality_high" classname="10_pbr_quality_high" time="0.791736" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--quality;high;--scene;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
environment light: 256x128, maps built in 13.4 ms; GPU ms: irradiance 0.100 (256 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 105.6 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_quality_reference" classname="10_pbr_quality_reference" time="0.807975" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;96x54;--quality;reference;--scene;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 96x54, headless
environment light: 256x128, maps built in 20.2 ms; GPU ms: irradiance 0.362 (1024 samples), BRDF table 0.233 (1024), prefiltered 1.987 (1024)
2 pipeline(s) built for 2 variant(s) of the plan in 105.6 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_quality" classname="10_pbr_bad_quality" time="0.214609" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--quality;best
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --quality expects low, medium, high or reference, got 'best'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt SEC...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_sample_shading" classname="10_pbr_sample_shading" time="0.924131" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x90;--msaa;4;--sample-shading;--output;/work/main/build/ci/tests/out/10_sample_shading.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x90, headless
2 pipeline(s) built for 2 variant(s) of the plan in 281.9 ms
wrote /work/main/build/ci/tests/out/10_sample_shading.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_sample_shading_invocations" classname="10_pbr_sample_shading_invocations" time="1.3" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/fragment_ratio.sh;/work/main/build/ci/bin/10_pbr;3.5;--msaa;4;--sample-shading
---- exit: 0
---- stdout:
fragment shader invocations: 3874 at 1x, 15497 with --msaa 4 --sample-shading
ratio 4.00, at least 3.5: ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_sample_shading_without_msaa" classname="10_pbr_sample_shading_without_msaa" time="0.582719" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--sample-shading
---- exit: 2
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 800x600, headless

---- stderr:
10_pbr: error: --sample-shading needs --msaa (or a preset) above 1

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png     ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_variant_smith-ggx_schlick" classname="10_pbr_variant_smith-ggx_schlick" time="0.738194" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_variant_smith-ggx_schlick;1e5;--hdr-format;rgba32f;--geometry;smith-ggx;--fresnel;schlick
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 90.9 ms
wrote /work/main/build/ci/tests/out/10_variant_smith-ggx_schlick.pfm
wrote /work/main/build/ci/tests/out/10_variant_smith-ggx_schlick.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 77624.7 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_variant_height-correlated_schlick" classname="10_pbr_variant_height-correlated_schlick" time="0.745781" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_variant_height-correlated_schlick;1e5;--hdr-format;rgba32f;--geometry;height-correlated;--fresnel;schlick
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 89.7 ms
wrote /work/main/build/ci/tests/out/10_variant_height-correlated_schlick.pfm
wrote /work/main/build/ci/tests/out/10_variant_height-correlated_schlick.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 77624.7 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_variant_height-correlated_exact" classname="10_pbr_variant_height-correlated_exact" time="0.731328" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_variant_height-correlated_exact;1e5;--hdr-format;rgba32f;--geometry;height-correlated;--fresnel;exact
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 93.1 ms
wrote /work/main/build/ci/tests/out/10_variant_height-correlated_exact.pfm
wrote /work/main/build/ci/tests/out/10_variant_height-correlated_exact.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 77616.9 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_variant_schlick-ggx_exact" classname="10_pbr_variant_schlick-ggx_exact" time="0.734086" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_variant_schlick-ggx_exact;1e5;--hdr-format;rgba32f;--geometry;schlick-ggx;--fresnel;exact
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 90.7 ms
wrote /work/main/build/ci/tests/out/10_variant_schlick-ggx_exact.pfm
wrote /work/main/build/ci/tests/out/10_variant_schlick-ggx_exact.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 77616.9 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_mirror_highlight" classname="10_pbr_fp16_mirror_highlight" time="0.741987" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/mirror_highlight.json;/work/main/build/ci/tests/out/10_fp16_mirror_highlight;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/mirror_highlight.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 97.1 ms
wrote /work/main/build/ci/tests/out/10_fp16_mirror_highlight.pfm
wrote /work/main/build/ci/tests/out/10_fp16_mirror_highlight.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 5368 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_sun_fp16" classname="10_pbr_fp16_sun_fp16" time="0.760867" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/sun_fp16.json;/work/main/build/ci/tests/out/10_fp16_sun_fp16;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/sun_fp16.json: 2 objects, 2 meshes (3970 triangles), 2 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 93.7 ms
wrote /work/main/build/ci/tests/out/10_fp16_sun_fp16.pfm
wrote /work/main/build/ci/tests/out/10_fp16_sun_fp16.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 65504 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_grazing" classname="10_pbr_fp16_grazing" time="0.746026" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/grazing.json;/work/main/build/ci/tests/out/10_fp16_grazing;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/grazing.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 107.2 ms
wrote /work/main/build/ci/tests/out/10_fp16_grazing.pfm
wrote /work/main/build/ci/tests/out/10_fp16_grazing.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.931641 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_light_on_surface" classname="10_pbr_fp16_light_on_surface" time="0.701004" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/light_on_surface.json;/work/main/build/ci/tests/out/10_fp16_light_on_surface;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/light_on_surface.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 1 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 55.8 ms
wrote /work/main/build/ci/tests/out/10_fp16_light_on_surface.pfm
wrote /work/main/build/ci/tests/out/10_fp16_light_on_surface.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 230.5 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_normal_away" classname="10_pbr_fp16_normal_away" time="0.760199" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/normal_away.json;/work/main/build/ci/tests/out/10_fp16_normal_away;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/normal_away.json: 1 objects, 1 meshes (2 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 115.3 ms
wrote /work/main/build/ci/tests/out/10_fp16_normal_away.pfm
wrote /work/main/build/ci/tests/out/10_fp16_normal_away.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 1.42578 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_degenerate" classname="10_pbr_fp16_degenerate" time="0.716233" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/hard/degenerate.json;/work/main/build/ci/tests/out/10_fp16_degenerate;1e6;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/hard/degenerate.json: 1 objects, 1 meshes (3 triangles), 1 materials, 1 images, 2 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
1 pipeline(s) built for 1 variant(s) of the plan in 59.6 ms
wrote /work/main/build/ci/tests/out/10_fp16_degenerate.pfm
wrote /work/main/build/ci/tests/out/10_fp16_degenerate.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 0.917969 (bound 1e+06)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_precise" classname="10_pbr_precise" time="0.910454" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_precise;1e5;--precise;--shading-precision;fp16
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
2 pipeline(s) built for 2 variant(s) of the plan in 251.1 ms
wrote /work/main/build/ci/tests/out/10_precise.pfm
wrote /work/main/build/ci/tests/out/10_precise.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 16.2717 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_sample_inputs" classname="10_pbr_sample_inputs" time="0.889208" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/tests/pbr/render_finite.sh;/work/main/build/ci/bin/10_pbr;/work/main/build/ci/tests/pbr_reference;/work/main/assets/scenes/default.json;/work/main/build/ci/tests/out/10_sample_inputs;1e5;--msaa;4;--sample-inputs
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 321x181, headless
2 pipeline(s) built for 2 variant(s) of the plan in 213.8 ms
wrote /work/main/build/ci/tests/out/10_sample_inputs.pfm
wrote /work/main/build/ci/tests/out/10_sample_inputs.png
frames rendered: 1
321x181 pixels, 0 channel(s) not finite or negative, largest luminance 19.8276 (bound 100000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_default" classname="10_pbr_fp16_default" time="0.898783" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;320x180;--shading-precision;fp16;--output;/work/main/build/ci/tests/out/10_fp16_default.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 320x180, headless
2 pipeline(s) built for 2 variant(s) of the plan in 241.8 ms
wrote /work/main/build/ci/tests/out/10_fp16_default.png
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_close" classname="10_pbr_fp16_close" time="0.221805" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;compare;/work/main/build/ci/tests/out/10_fp16_default.png;/work/main/build/ci/tests/out/10_default.png;2;0.01
---- exit: 0
---- stdout:
compare: 148 of 57600 pixels differ by more than 2 (budget 576), worst 138

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_fp16_used" classname="10_pbr_fp16_used" time="0.214035" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;differ;/work/main/build/ci/tests/out/10_fp16_default.png;/work/main/build/ci/tests/out/10_default.png;0;0.0001
---- exit: 0
---- stdout:
differ: 1878 of 57600 pixels differ by more than 0 (at least 6 wanted)

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_precise_spirv" classname="10_pbr_precise_spirv" time="0.224539" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /usr/bin/spirv-dis;/work/main/build/ci/shaders/pbr_precise.frag.spv
---- exit: 0
---- stdout:
; SPIR-V
; Version: 1.5
; Generator: Khronos Glslang Reference Front End; 11
; Bound: 1672
; Schema: 0
               OpCapability Shader
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %_ %__0 %normal_0 %gl_FrontFacing %normalMap %uv %tangent %baseColourMap %metallicRoughnessMap %occlusionMap %emissiveMap %__1 %worldPosition %outColour %brdfLut %prefilteredMap %irradianceMap
               OpExecutionMode %main OriginUpperLeft
               OpSource GLSL 450
               OpSourceExtension "GL_GOOGLE_cpp_style_line_directive"
               OpSourceExtension "GL_GOOGLE_include_directive"
               OpName %main "main"
               OpName %allFinite_vf3_ "allFinite(vf3;"
               OpName %v "v"
               OpName %isFiniteValue_f1_ "isFiniteValue(f1;"
               OpName %x "x"
               O...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_sample_spirv" classname="10_pbr_sample_spirv" time="0.222949" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /usr/bin/spirv-dis;/work/main/build/ci/shaders/pbr_sample.frag.spv
---- exit: 0
---- stdout:
; SPIR-V
; Version: 1.5
; Generator: Khronos Glslang Reference Front End; 11
; Bound: 1672
; Schema: 0
               OpCapability Shader
               OpCapability SampleRateShading
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %_ %__0 %normal_0 %gl_FrontFacing %normalMap %uv %tangent %baseColourMap %metallicRoughnessMap %occlusionMap %emissiveMap %__1 %worldPosition %outColour %brdfLut %prefilteredMap %irradianceMap
               OpExecutionMode %main OriginUpperLeft
               OpSource GLSL 450
               OpSourceExtension "GL_GOOGLE_cpp_style_line_directive"
               OpSourceExtension "GL_GOOGLE_include_directive"
               OpName %main "main"
               OpName %allFinite_vf3_ "allFinite(vf3;"
               OpName %v "v"
               OpName %isFiniteValue_f1_ "isFiniteValue(f1;"
...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_ggx_d_precise_pbr.frag" classname="10_pbr_ggx_d_precise_pbr.frag" time="0.220364" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /usr/bin/spirv-dis;/work/main/build/ci/shaders/pbr.frag.spv
---- exit: 0
---- stdout:
; SPIR-V
; Version: 1.5
; Generator: Khronos Glslang Reference Front End; 11
; Bound: 1672
; Schema: 0
               OpCapability Shader
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %_ %__0 %normal_0 %gl_FrontFacing %normalMap %uv %tangent %baseColourMap %metallicRoughnessMap %occlusionMap %emissiveMap %__1 %worldPosition %outColour %brdfLut %prefilteredMap %irradianceMap
               OpExecutionMode %main OriginUpperLeft
               OpSource GLSL 450
               OpSourceExtension "GL_GOOGLE_cpp_style_line_directive"
               OpSourceExtension "GL_GOOGLE_include_directive"
               OpName %main "main"
               OpName %allFinite_vf3_ "allFinite(vf3;"
               OpName %v "v"
               OpName %isFiniteValue_f1_ "isFiniteValue(f1;"
               OpName %x "x"
               OpName %s...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_ggx_d_precise_pbr_half.frag" classname="10_pbr_ggx_d_precise_pbr_half.frag" time="0.22526" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /usr/bin/spirv-dis;/work/main/build/ci/shaders/pbr_half.frag.spv
---- exit: 0
---- stdout:
; SPIR-V
; Version: 1.5
; Generator: Khronos Glslang Reference Front End; 11
; Bound: 1905
; Schema: 0
               OpCapability Shader
               OpCapability Float16
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %_ %__0 %normal_0 %gl_FrontFacing %normalMap %uv %tangent %baseColourMap %metallicRoughnessMap %occlusionMap %emissiveMap %__1 %worldPosition %outColour %brdfLut %prefilteredMap %irradianceMap
               OpExecutionMode %main OriginUpperLeft
               OpSource GLSL 450
               OpSourceExtension "GL_EXT_shader_explicit_arithmetic_types_float16"
               OpSourceExtension "GL_GOOGLE_cpp_style_line_directive"
               OpSourceExtension "GL_GOOGLE_include_directive"
               OpName %main "main"
               OpName %allFinite_vf3_ "allFinite(vf3;"
               OpNa...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_ggx_d_precise_numerics_half.comp" classname="10_pbr_ggx_d_precise_numerics_half.comp" time="0.234938" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /usr/bin/spirv-dis;/work/main/build/ci/shaders/numerics_half.comp.spv
---- exit: 0
---- stdout:
; SPIR-V
; Version: 1.5
; Generator: Khronos Glslang Reference Front End; 11
; Bound: 3084
; Schema: 0
               OpCapability Shader
               OpCapability Float16
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main" %gl_GlobalInvocationID %push %_ %__0
               OpExecutionMode %main LocalSize 64 1 1
               OpSource GLSL 450
               OpSourceExtension "GL_EXT_shader_explicit_arithmetic_types_float16"
               OpSourceExtension "GL_GOOGLE_cpp_style_line_directive"
               OpSourceExtension "GL_GOOGLE_include_directive"
               OpName %main "main"
               OpName %allFinite_vf3_ "allFinite(vf3;"
               OpName %v "v"
               OpName %isFiniteValue_f1_ "isFiniteValue(f1;"
               OpName %x "x"
               OpName %finiteOr_f1_f1_ "finiteOr(...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_max_lights" classname="10_pbr_max_lights" time="0.298088" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--print-plan;--scene;/work/main/assets/scenes/effects/eight_points.json;--max-lights;3
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 3 point light(s) (lights[0], lights[6], lights[7]), 0 spot light(s), 0 directional light(s); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 383 instructions
    asked for by 16: objects[0] objects[0] (material objects[0]), objects[1] objects[1] (material objects[1]), objects[2] objects[2] (material objects[2]), objects[3] objects[3] (material objects[3]), objects[4] objects[4] (material objects[4]), objects[5] objects[5] (material objects[5]), objects[6] objects[6] (material objects[6]), objects[7] objects[7] (material objects[7]), objects[8] objects[8] (material objects[8]), objects[9] objects[9] (material objects[9]), objects[10] objects[10] (material objects[10]), objects[11] objects[11] (material objects[11]), objects[12] objects[12] (material objects[12]), objects[13] object...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_precision" classname="10_pbr_bad_precision" time="0.216416" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--shading-precision;fp8
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --shading-precision expects fp32 or fp16, got 'fp8'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt SEC...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_sample_inputs_without_msaa" classname="10_pbr_sample_inputs_without_msaa" time="0.592249" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--sample-inputs
---- exit: 2
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 800x600, headless

---- stderr:
10_pbr: error: --sample-inputs needs --msaa (or a preset) above 1

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png       ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_max_lights" classname="10_pbr_bad_max_lights" time="0.215486" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--max-lights;some
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --max-lights expects an integer in [0, 1048576], got 'some'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt S...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_geometry" classname="10_pbr_bad_geometry" time="0.216307" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--geometry;beckmann
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --geometry expects schlick-ggx, smith-ggx or height-correlated, got 'beckmann'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_bad_fresnel" classname="10_pbr_bad_fresnel" time="0.218915" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--fresnel;cook
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --fresnel expects schlick or exact, got 'cook'

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame times
  --dt SECONDS          ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_pass" classname="10_pbr_pass" time="0.781827" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;160x120;--frames;2;--dt;0;--output;/work/main/build/ci/tests/out/10_pass.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
2 pipeline(s) built for 2 variant(s) of the plan in 109.3 ms
wrote /work/main/build/ci/tests/out/10_pass.png
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;coverage;/work/main/build/ci/tests/out/10_pass.png;0.05
---- exit: 0
coverage: 19200 of 19200 pixels drawn (at least 960 wanted)

</system-out>
	</testcase>
	<testcase name="10_pbr_dynamic" classname="10_pbr_dynamic" time="0.759826" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;160x120;--frames;2;--dt;0;--dynamic-rendering;--output;/work/main/build/ci/tests/out/10_pbr_dynamic.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
2 pipeline(s) built for 2 variant(s) of the plan in 110.4 ms
wrote /work/main/build/ci/tests/out/10_pbr_dynamic.png
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;compare;/work/main/build/ci/tests/out/10_pass.png;/work/main/build/ci/tests/out/10_pbr_dynamic.png;0;0
---- exit: 0
compare: 0 of 19200 pixels differ by more than 0 (budget 0), worst 0

</system-out>
	</testcase>
	<testcase name="10_pbr_pass_msaa4" classname="10_pbr_pass_msaa4" time="0.753595" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;160x120;--frames;2;--dt;0;--msaa;4;--output;/work/main/build/ci/tests/out/10_pass_msaa4.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
2 pipeline(s) built for 2 variant(s) of the plan in 107.9 ms
wrote /work/main/build/ci/tests/out/10_pass_msaa4.png
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;coverage;/work/main/build/ci/tests/out/10_pass_msaa4.png;0.05
---- exit: 0
coverage: 19200 of 19200 pixels drawn (at least 960 wanted)

</system-out>
	</testcase>
	<testcase name="10_pbr_dynamic_msaa4" classname="10_pbr_dynamic_msaa4" time="0.771661" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;160x120;--frames;2;--dt;0;--msaa;4;--dynamic-rendering;--output;/work/main/build/ci/tests/out/10_pbr_dynamic_msaa4.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
2 pipeline(s) built for 2 variant(s) of the plan in 111.1 ms
wrote /work/main/build/ci/tests/out/10_pbr_dynamic_msaa4.png
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;compare;/work/main/build/ci/tests/out/10_pass_msaa4.png;/work/main/build/ci/tests/out/10_pbr_dynamic_msaa4.png;0;0
---- exit: 0
compare: 0 of 19200 pixels differ by more than 0 (budget 0), worst 0

</system-out>
	</testcase>
	<testcase name="10_pbr_background_msaa1" classname="10_pbr_background_msaa1" time="0.687787" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--frames;2;--dt;0;--msaa;1;--scene;/work/main/tests/data/scenes/background_only.json;--hdr-format;rgba32f;--output-float;/work/main/build/ci/tests/out/10_background_1.pfm
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/background_only.json: 0 objects, 0 meshes (0 triangles), 0 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
environment light: 256x128, maps built in 13.5 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
0 pipeline(s) built for 0 variant(s) of the plan in 0.0 ms
wrote /work/main/build/ci/tests/out/10_background_1.pfm
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/ibl_reference;--background-check;/work/main/tests/data/scenes/background_only.json;/work/main/build/ci/tests/out/10_background_1.pfm
---- exit: 0
160x120 pixels against the lookup in double: 0 channel(s) outside the...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_background_msaa4" classname="10_pbr_background_msaa4" time="0.689384" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;160x120;--frames;2;--dt;0;--msaa;4;--scene;/work/main/tests/data/scenes/background_only.json;--hdr-format;rgba32f;--output-float;/work/main/build/ci/tests/out/10_background_4.pfm
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/background_only.json: 0 objects, 0 meshes (0 triangles), 0 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 160x120, headless
environment light: 256x128, maps built in 15.0 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.546 (256)
0 pipeline(s) built for 0 variant(s) of the plan in 0.0 ms
wrote /work/main/build/ci/tests/out/10_background_4.pfm
frames rendered: 2

---- stderr:

---- then: /work/main/build/ci/tests/ibl_reference;--background-check;/work/main/tests/data/scenes/background_only.json;/work/main/build/ci/tests/out/10_background_4.pfm
---- exit: 0
160x120 pixels against the lookup in double: 0 channel(s) outside the...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_background_in_plan" classname="10_pbr_background_in_plan" time="0.338969" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--print-plan;--scene;/work/main/assets/scenes/environment.json
---- exit: 0
---- stdout:
plan: 2 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s), environment light (environment), environment background (background); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 276 instructions
    asked for by 25: objects[0] sphere m0.00 r0.05 (material sphere m0.00 r0.05), objects[1] sphere m0.00 r0.29 (material sphere m0.00 r0.29), objects[2] sphere m0.00 r0.53 (material sphere m0.00 r0.53), objects[3] sphere m0.00 r0.76 (material sphere m0.00 r0.76), objects[4] sphere m0.00 r1.00 (material sphere m0.00 r1.00), objects[5] sphere m0.25 r0.05 (material sphere m0.25 r0.05), objects[6] sphere m0.25 r0.29 (material sphere m0.25 r0.29), objects[7] sphere m0.25 r0.53 (material sphere m0.25 r0.53), objects[8] sphere m0.25 r0.76 (material sphere m0.25 r0.76), objects[9] sphere m0.25 r1.00 (material sphere m0.2...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_background_absent" classname="10_pbr_background_absent" time="0.337854" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--print-plan;--scene;/work/main/assets/scenes/environment.json;--background;color
---- exit: 0
---- stdout:
plan: 2 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s), environment light (environment); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 276 instructions
    asked for by 25: objects[0] sphere m0.00 r0.05 (material sphere m0.00 r0.05), objects[1] sphere m0.00 r0.29 (material sphere m0.00 r0.29), objects[2] sphere m0.00 r0.53 (material sphere m0.00 r0.53), objects[3] sphere m0.00 r0.76 (material sphere m0.00 r0.76), objects[4] sphere m0.00 r1.00 (material sphere m0.00 r1.00), objects[5] sphere m0.25 r0.05 (material sphere m0.25 r0.05), objects[6] sphere m0.25 r0.29 (material sphere m0.25 r0.29), objects[7] sphere m0.25 r0.53 (material sphere m0.25 r0.53), objects[8] sphere m0.25 r0.76 (material sphere m0.25 r0.76), objects[9] sphere m0.25 r1.00 (material sphere m0.25 r1.00), objects[...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_background_flag_needs_environment" classname="10_pbr_background_flag_needs_environment" time="0.214342" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--print-plan;--background;environment
---- exit: 2
---- stdout:

---- stderr:
10_pbr: error: --background environment: the scene has no environment

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU frame...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_brdf_guide" classname="10_pbr_no_lights_brdf_guide" time="0.694758" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--brdf;guide
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.6 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_brdf_guide_uber" classname="10_pbr_no_lights_brdf_guide_uber" time="0.722927" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--brdf;guide;--uber
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan (uber shader) in 115.2 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_show_D" classname="10_pbr_no_lights_show_D" time="0.661513" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--show;D
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 56.1 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_show_diffuse" classname="10_pbr_no_lights_show_diffuse" time="0.659894" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--show;diffuse
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 58.8 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_show_normal" classname="10_pbr_no_lights_show_normal" time="0.680763" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--show;normal
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 84.0 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_geometry_smith_ggx" classname="10_pbr_no_lights_geometry_smith_ggx" time="0.677496" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--geometry;smith-ggx
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 65.0 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_no_lights_fresnel_exact" classname="10_pbr_no_lights_fresnel_exact" time="0.690786" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--scene;/work/main/tests/data/scenes/plan_no_lights.json;--fresnel;exact
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
1 pipeline(s) built for 1 variant(s) of the plan in 65.5 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_guide_environment_only" classname="10_pbr_guide_environment_only" time="0.885989" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--brdf;guide;--scene;/work/main/assets/scenes/environment.json;--irradiance-samples;64;--prefilter-samples;64;--lut-samples;64
---- exit: 0
---- stdout:
scene /work/main/assets/scenes/environment.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
environment light: 256x128, maps built in 11.7 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.018 (64), prefiltered 0.182 (64)
2 pipeline(s) built for 2 variant(s) of the plan in 212.2 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_guide_max_lights_0" classname="10_pbr_guide_max_lights_0" time="0.781918" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--validation;strict;--size;32x24;--brdf;guide;--max-lights;0
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 0 lights, ambient light
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
2 pipeline(s) built for 2 variant(s) of the plan in 150.2 ms
frames rendered: 1

---- stderr:

</system-out>
	</testcase>
	<testcase name="10_pbr_max_exponent_rgba16f_exposure_2" classname="10_pbr_max_exponent_rgba16f_exposure_2" time="0.72182" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;32x24;--scene;/work/main/tests/data/scenes/max_exponent_environment.json;--hdr-format;rgba16f;--exposure;2;--output;/work/main/build/ci/tests/out/10_max_exponent_rgba16f_2.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/max_exponent_environment.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
environment light: 8x4, maps built in 12.0 ms; GPU ms: irradiance 0.032 (64 samples), BRDF table 0.038 (256), prefiltered 0.498 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 51.3 ms
wrote /work/main/build/ci/tests/out/10_max_exponent_rgba16f_2.png
frames rendered: 1

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;uniform;/work/main/build/ci/tests/out/10_max_exponent_rgba16f_2.png;255;255;255
---- exit: 0
uniform: 0 of 768 pixels are not 255 255 255

</system-out>
	</testcase>
	<testcase name="10_pbr_max_exponent_rgba16f_exposure_1e6" classname="10_pbr_max_exponent_rgba16f_exposure_1e6" time="0.706368" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;32x24;--scene;/work/main/tests/data/scenes/max_exponent_environment.json;--hdr-format;rgba16f;--exposure;1e6;--output;/work/main/build/ci/tests/out/10_max_exponent_rgba16f_1e6.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/max_exponent_environment.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
environment light: 8x4, maps built in 9.9 ms; GPU ms: irradiance 0.032 (64 samples), BRDF table 0.038 (256), prefiltered 0.498 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 51.4 ms
wrote /work/main/build/ci/tests/out/10_max_exponent_rgba16f_1e6.png
frames rendered: 1

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;uniform;/work/main/build/ci/tests/out/10_max_exponent_rgba16f_1e6.png;255;255;255
---- exit: 0
uniform: 0 of 768 pixels are not 255 255 255

</system-out>
	</testcase>
	<testcase name="10_pbr_max_exponent_rgba32f_exposure_2" classname="10_pbr_max_exponent_rgba32f_exposure_2" time="0.720961" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;32x24;--scene;/work/main/tests/data/scenes/max_exponent_environment.json;--hdr-format;rgba32f;--exposure;2;--output;/work/main/build/ci/tests/out/10_max_exponent_rgba32f_2.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/max_exponent_environment.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
environment light: 8x4, maps built in 10.2 ms; GPU ms: irradiance 0.032 (64 samples), BRDF table 0.038 (256), prefiltered 0.498 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 51.9 ms
wrote /work/main/build/ci/tests/out/10_max_exponent_rgba32f_2.png
frames rendered: 1

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;uniform;/work/main/build/ci/tests/out/10_max_exponent_rgba32f_2.png;255;255;255
---- exit: 0
uniform: 0 of 768 pixels are not 255 255 255

</system-out>
	</testcase>
	<testcase name="10_pbr_max_exponent_rgba32f_exposure_1e6" classname="10_pbr_max_exponent_rgba32f_exposure_1e6" time="0.719193" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--size;32x24;--scene;/work/main/tests/data/scenes/max_exponent_environment.json;--hdr-format;rgba32f;--exposure;1e6;--output;/work/main/build/ci/tests/out/10_max_exponent_rgba32f_1e6.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/max_exponent_environment.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, an environment image
10_pbr on NVIDIA H100 80GB HBM3, 32x24, headless
environment light: 8x4, maps built in 11.8 ms; GPU ms: irradiance 0.032 (64 samples), BRDF table 0.040 (256), prefiltered 0.498 (256)
1 pipeline(s) built for 1 variant(s) of the plan in 51.4 ms
wrote /work/main/build/ci/tests/out/10_max_exponent_rgba32f_1e6.png
frames rendered: 1

---- stderr:

---- then: /work/main/build/ci/tests/imgcheck;uniform;/work/main/build/ci/tests/out/10_max_exponent_rgba32f_1e6.png;255;255;255
---- exit: 0
uniform: 0 of 768 pixels are not 255 255 255

</system-out>
	</testcase>
	<testcase name="10_pbr_bad_overlay" classname="10_pbr_bad_overlay" time="0.216014" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/10_pbr;--headless;--overlay;yes
---- exit: 2
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/default.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, ambient light

---- stderr:
10_pbr: error: --overlay expects on or off, not "yes"

usage: 10_pbr [options]
Physically based shading: a JSON scene of spheres and models under analytic and image-based light.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pf...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_integrate_euler" classname="11_particles_integrate_euler" time="0.981067" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--scene;/work/main/tests/data/particles/everything.json;--integrator;euler;--dump-particles;/work/main/build/ci/tests/out/11_int_euler.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator euler, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 61.2 ms
particle update: 256 invocations per workgroup, 990 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buffer;...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_integrate_semi-implicit" classname="11_particles_integrate_semi-implicit" time="0.942881" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--scene;/work/main/tests/data/particles/everything.json;--integrator;semi-implicit;--dump-particles;/work/main/build/ci/tests/out/11_int_semi-implicit.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.5 ms
particle update: 256 invocations per workgroup, 990 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_integrate_verlet" classname="11_particles_integrate_verlet" time="0.91763" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--scene;/work/main/tests/data/particles/everything.json;--integrator;verlet;--dump-particles;/work/main/build/ci/tests/out/11_int_verlet.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator verlet, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.5 ms
particle update: 256 invocations per workgroup, 1005 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buf...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_integrate_rk4" classname="11_particles_integrate_rk4" time="0.934574" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--scene;/work/main/tests/data/particles/everything.json;--integrator;rk4;--dump-particles;/work/main/build/ci/tests/out/11_int_rk4.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator rk4, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.6 ms
particle update: 256 invocations per workgroup, 1042 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buffer; buff...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_same_events" classname="11_particles_same_events" time="0.764608" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--scene;/work/main/tests/data/particles/everything_ulp.json;--integrator;semi-implicit;--dump-particles;/work/main/build/ci/tests/out/11_int_ulp.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything_ulp.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 44.3 ms
particle update: 256 invocations per workgroup, 990 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the f...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_integrate_exact" classname="11_particles_integrate_exact" time="0.916051" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;100;--dt;0.01;--scene;/work/main/tests/data/particles/drag.json;--dump-particles;/work/main/build/ci/tests/out/11_int_exact.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/drag.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 4 from 1 emitter(s), integrator exact, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.0 ms
particle update: 256 invocations per workgroup, 1017 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buffer; buffer barri...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_closed_form_projectile" classname="11_particles_closed_form_projectile" time="0.945108" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;100;--dt;0.01;--scene;/work/main/tests/data/particles/projectile.json;--dump-particles;/work/main/build/ci/tests/out/11_closed_projectile.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/projectile.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 4 from 1 emitter(s), integrator exact, 1 substep(s) per frame at least, steps of at most 0.1 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: left out (no forces.drag, or zero)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 46.5 ms
particle update: 256 invocations per workgroup, 952 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_closed_form_drag" classname="11_particles_closed_form_drag" time="0.812103" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;100;--dt;0.01;--scene;/work/main/tests/data/particles/drag.json;--dump-particles;/work/main/build/ci/tests/out/11_closed_drag.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/drag.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 4 from 1 emitter(s), integrator exact, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.8 ms
particle update: 256 invocations per workgroup, 1017 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buffer; buffer bar...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_euler_64" classname="11_particles_order_orbit_order_euler_64" time="0.916031" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;64;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_64.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 64 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.9 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles
particle update: on the...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_euler_128" classname="11_particles_order_orbit_order_euler_128" time="0.771075" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;128;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_128.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 128 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.6 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles
particle update: on ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_euler_256" classname="11_particles_order_orbit_order_euler_256" time="0.765924" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;256;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_256.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 256 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.9 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles
particle update: on ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_euler" classname="11_particles_order_orbit_order_euler" time="0.216269" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_64.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_128.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_euler_256.json;--order;1
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.0122718 s: largest position error 0.125076 m (the truth's own: 5.31e-11 m)
  h = 0.00613592 s: largest position error 0.0643776 m (the truth's own: 5.31e-11 m)
  h = 0.00306796 s: largest position error 0.0326747 m (the truth's own: 5.31e-11 m)
euler: measured order 0.968 (expected 1 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_euler_64" classname="11_particles_order_orbit_drag_order_euler_64" time="0.909727" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;64;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_64.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 64 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.6 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB of particles
particle upda...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_euler_128" classname="11_particles_order_orbit_drag_order_euler_128" time="0.76323" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;128;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_128.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 128 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.7 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB of particles
particle u...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_euler_256" classname="11_particles_order_orbit_drag_order_euler_256" time="0.753359" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;256;--integrator;euler;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_256.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 256 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.7 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB of particles
particle u...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_euler" classname="11_particles_order_orbit_drag_order_euler" time="0.212527" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_drag_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_64.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_128.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_euler_256.json;--order;1
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.0122718 s: largest position error 0.250842 m (the truth's own: 3.63e-11 m)
  h = 0.00613592 s: largest position error 0.134151 m (the truth's own: 3.63e-11 m)
  h = 0.00306796 s: largest position error 0.0690998 m (the truth's own: 3.63e-11 m)
euler: measured order 0.930 (expected 1 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_semi-implicit_64" classname="11_particles_order_orbit_order_semi-implicit_64" time="0.938324" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;64;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_64.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 64 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.9 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_semi-implicit_128" classname="11_particles_order_orbit_order_semi-implicit_128" time="0.766271" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;128;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_128.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 128 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.6 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of partic...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_semi-implicit_256" classname="11_particles_order_orbit_order_semi-implicit_256" time="0.753062" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;256;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_256.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 256 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.3 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of partic...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_semi-implicit" classname="11_particles_order_orbit_order_semi-implicit" time="0.216749" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_64.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_128.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_semi-implicit_256.json;--order;1
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.0122718 s: largest position error 0.0246446 m (the truth's own: 5.31e-11 m)
  h = 0.00613592 s: largest position error 0.0123703 m (the truth's own: 5.31e-11 m)
  h = 0.00306796 s: largest position error 0.00619689 m (the truth's own: 5.31e-11 m)
semi-implicit: measured order 0.996 (expected 1 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_semi-implicit_64" classname="11_particles_order_orbit_drag_order_semi-implicit_64" time="0.910567" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;64;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_64.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 64 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 44.0 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB of...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_semi-implicit_128" classname="11_particles_order_orbit_drag_order_semi-implicit_128" time="0.75231" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;128;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_128.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 128 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.7 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_semi-implicit_256" classname="11_particles_order_orbit_drag_order_semi-implicit_256" time="0.755443" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;4;--dt;0.7853981634;--substeps;256;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_256.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 256 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.8 ms
particle update: 256 invocations per workgroup, 964 SPIR-V instructions, 0.0 MiB...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_semi-implicit" classname="11_particles_order_orbit_drag_order_semi-implicit" time="0.213759" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_drag_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_64.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_128.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_semi-implicit_256.json;--order;1
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.0122718 s: largest position error 0.026895 m (the truth's own: 3.63e-11 m)
  h = 0.00613592 s: largest position error 0.0134616 m (the truth's own: 3.63e-11 m)
  h = 0.00306796 s: largest position error 0.00694338 m (the truth's own: 3.63e-11 m)
semi-implicit: measured order 0.977 (expected 1 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_verlet_8" classname="11_particles_order_orbit_order_verlet_8" time="0.926273" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;8;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_8.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 8 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.1 ms
particle update: 256 invocations per workgroup, 973 SPIR-V instructions, 0.0 MiB of particles
particle update: on the g...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_verlet_16" classname="11_particles_order_orbit_order_verlet_16" time="0.76053" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;16;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_16.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 16 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.5 ms
particle update: 256 invocations per workgroup, 973 SPIR-V instructions, 0.0 MiB of particles
particle update: on th...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_verlet_32" classname="11_particles_order_orbit_order_verlet_32" time="0.76258" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;32;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_32.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 32 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.4 ms
particle update: 256 invocations per workgroup, 973 SPIR-V instructions, 0.0 MiB of particles
particle update: on th...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_verlet" classname="11_particles_order_orbit_order_verlet" time="0.211921" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_8.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_16.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_verlet_32.json;--order;2
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.392699 s: largest position error 0.170307 m (the truth's own: 5.31e-11 m)
  h = 0.19635 s: largest position error 0.0441445 m (the truth's own: 5.31e-11 m)
  h = 0.0981748 s: largest position error 0.0111446 m (the truth's own: 5.31e-11 m)
verlet: measured order 1.967 (expected 2 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_verlet_8" classname="11_particles_order_orbit_drag_order_verlet_8" time="0.916949" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;8;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_8.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 8 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.0 ms
particle update: 256 invocations per workgroup, 978 SPIR-V instructions, 0.0 MiB of particles
particle update...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_verlet_16" classname="11_particles_order_orbit_drag_order_verlet_16" time="0.774524" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;16;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_16.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 16 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.9 ms
particle update: 256 invocations per workgroup, 978 SPIR-V instructions, 0.0 MiB of particles
particle upd...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_verlet_32" classname="11_particles_order_orbit_drag_order_verlet_32" time="0.756474" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;32;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_32.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 32 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.6 ms
particle update: 256 invocations per workgroup, 978 SPIR-V instructions, 0.0 MiB of particles
particle upd...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_verlet" classname="11_particles_order_orbit_drag_order_verlet" time="0.216588" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_drag_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_8.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_16.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_verlet_32.json;--order;2
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.392699 s: largest position error 0.316723 m (the truth's own: 3.63e-11 m)
  h = 0.19635 s: largest position error 0.0935912 m (the truth's own: 3.63e-11 m)
  h = 0.0981748 s: largest position error 0.0247566 m (the truth's own: 3.63e-11 m)
verlet: measured order 1.839 (expected 2 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_rk4_8" classname="11_particles_order_orbit_order_rk4_8" time="0.918635" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;8;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_8.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 8 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.5 ms
particle update: 256 invocations per workgroup, 1008 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_rk4_16" classname="11_particles_order_orbit_order_rk4_16" time="0.746833" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;16;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_16.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 16 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 41.7 ms
particle update: 256 invocations per workgroup, 1008 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphi...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_rk4_32" classname="11_particles_order_orbit_order_rk4_32" time="0.749787" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;32;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_32.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 32 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.2 ms
particle update: 256 invocations per workgroup, 1008 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphi...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_order_rk4" classname="11_particles_order_orbit_order_rk4" time="0.214266" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_8.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_16.json;/work/main/build/ci/tests/out/11_particles_order_orbit_order_rk4_32.json;--order;4
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.392699 s: largest position error 0.00306242 m (the truth's own: 5.31e-11 m)
  h = 0.19635 s: largest position error 0.000156811 m (the truth's own: 5.31e-11 m)
  h = 0.0981748 s: largest position error 8.63389e-06 m (the truth's own: 5.31e-11 m)
rk4: measured order 4.235 (expected 4 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_rk4_8" classname="11_particles_order_orbit_drag_order_rk4_8" time="0.907952" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;8;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_8.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 8 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.5 ms
particle update: 256 invocations per workgroup, 1013 SPIR-V instructions, 0.0 MiB of particles
particle update: on the...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_rk4_16" classname="11_particles_order_orbit_drag_order_rk4_16" time="0.743767" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;16;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_16.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 16 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.3 ms
particle update: 256 invocations per workgroup, 1013 SPIR-V instructions, 0.0 MiB of particles
particle update: on ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_rk4_32" classname="11_particles_order_orbit_drag_order_rk4_32" time="0.763418" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;16x16;--frames;1;--dt;3.14159265;--substeps;32;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit_drag_order.json;--dump-particles;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_32.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit_drag_order.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 32 substep(s) per frame at least, steps of at most 10 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.1 ms
particle update: 256 invocations per workgroup, 1013 SPIR-V instructions, 0.0 MiB of particles
particle update: on ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_order_orbit_drag_order_rk4" classname="11_particles_order_orbit_drag_order_rk4" time="0.217088" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/particle_reference;order;/work/main/tests/data/particles/orbit_drag_order.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_8.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_16.json;/work/main/build/ci/tests/out/11_particles_order_orbit_drag_order_rk4_32.json;--order;2
---- exit: 0
---- stdout:
order against the true motion (Dormand-Prince 5(4) in double):
  h = 0.392699 s: largest position error 0.0138404 m (the truth's own: 3.63e-11 m)
  h = 0.19635 s: largest position error 0.00293802 m (the truth's own: 3.63e-11 m)
  h = 0.0981748 s: largest position error 0.000714029 m (the truth's own: 3.63e-11 m)
rk4: measured order 2.138 (expected 2 +- 0.3)
order ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_energy_semi-implicit" classname="11_particles_energy_semi-implicit" time="0.963597" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--size;16x16;--frames;500;--dt;0.05;--substeps;20;--integrator;semi-implicit;--scene;/work/main/tests/data/particles/orbit.json;--dump-particles;/work/main/build/ci/tests/out/11_energy_semi-implicit.json;--dump-every;10
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator semi-implicit, 20 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.8 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles
particl...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_energy_verlet" classname="11_particles_energy_verlet" time="0.956398" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--size;16x16;--frames;500;--dt;0.05;--substeps;20;--integrator;verlet;--scene;/work/main/tests/data/particles/orbit.json;--dump-particles;/work/main/build/ci/tests/out/11_energy_verlet.json;--dump-every;10
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator verlet, 20 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.9 ms
particle update: 256 invocations per workgroup, 973 SPIR-V instructions, 0.0 MiB of particles
particle update: on the grap...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_energy_rk4" classname="11_particles_energy_rk4" time="0.925587" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--size;16x16;--frames;500;--dt;0.05;--substeps;20;--integrator;rk4;--scene;/work/main/tests/data/particles/orbit.json;--dump-particles;/work/main/build/ci/tests/out/11_energy_rk4.json;--dump-every;10
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator rk4, 20 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.6 ms
particle update: 256 invocations per workgroup, 1008 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics que...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_energy_euler" classname="11_particles_energy_euler" time="0.923827" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--size;16x16;--frames;500;--dt;0.05;--substeps;20;--integrator;euler;--scene;/work/main/tests/data/particles/orbit.json;--dump-particles;/work/main/build/ci/tests/out/11_energy_euler.json;--dump-every;10
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/orbit.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 2 from 2 emitter(s), integrator euler, 20 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 16x16, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.7 ms
particle update: 256 invocations per workgroup, 959 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphic...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_finite_dt_half" classname="11_particles_finite_dt_half" time="1.26929" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;6;--particles;4096;--dt;0.5;--dump-particles;/work/main/build/ci/tests/out/11_finite_dt_half.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 11.8 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.549 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 300.7 ms
particle update: 256 invocations per workgrou...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_finite_hitch" classname="11_particles_finite_hitch" time="0.949857" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;6;--particles;4096;--dt;10;--dump-particles;/work/main/build/ci/tests/out/11_finite_hitch.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 16.2 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 114.1 ms
particle update: 256 invocations per workgroup, ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_finite_late" classname="11_particles_finite_late" time="0.948659" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;6;--particles;4096;--start-tick;6000000;--dump-particles;/work/main/build/ci/tests/out/11_finite_late.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 12.1 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 110.5 ms
particle update: 256 invocations per...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_finite_wrap" classname="11_particles_finite_wrap" time="0.912177" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;6;--particles;4096;--start-tick;4294967290;--dump-particles;/work/main/build/ci/tests/out/11_finite_wrap.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 9.2 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 110.3 ms
particle update: 256 invocations p...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_finite_nonfinite" classname="11_particles_finite_nonfinite" time="0.790027" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;6;--particles;4096;--scene;/work/main/tests/data/particles/nonfinite.json;--dump-particles;/work/main/build/ci/tests/out/11_finite_nonfinite.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/nonfinite.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 4096 from 1 emitter(s), integrator verlet, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: compiled in (forces.attractor)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 46.4 ms
particle update: 256 invocations per workgroup, 973 SPIR-V instructions, 0.2 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_layout_aos" classname="11_particles_layout_aos" time="0.898934" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;20;--dt;0.02;--layout;aos;--scene;/work/main/tests/data/particles/everything.json;--dump-particles;/work/main/build/ci/tests/out/11_layout_aos.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, AoS, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.0 ms
particle update: 256 invocations per workgroup, 968 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buff...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_layout_soa" classname="11_particles_layout_soa" time="0.756618" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;20;--dt;0.02;--layout;soa;--scene;/work/main/tests/data/particles/everything.json;--dump-particles;/work/main/build/ci/tests/out/11_layout_soa.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.9 ms
particle update: 256 invocations per workgroup, 990 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buff...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_layouts_equal" classname="11_particles_layouts_equal" time="0.413083" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /usr/bin/cmake;-E;compare_files;/work/main/build/ci/tests/out/11_layout_aos.json;/work/main/build/ci/tests/out/11_layout_soa.json
---- exit: 0
---- stdout:

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_queue_graphics" classname="11_particles_queue_graphics" time="0.785772" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;20;--dt;0.02;--update-queue;graphics;--scene;/work/main/tests/data/particles/everything.json;--dump-every;5;--dump-particles;/work/main/build/ci/tests/out/11_queue_graphics.json;--compare-bandwidth;--timings;/work/main/build/ci/tests/out/11_queue_graphics_timings.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.7 ms
particle update: 256 invocations per workgroup, 990...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_queue_compute" classname="11_particles_queue_compute" time="0.996402" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;20;--dt;0.02;--update-queue;compute;--scene;/work/main/tests/data/particles/everything.json;--dump-every;5;--dump-particles;/work/main/build/ci/tests/out/11_queue_compute.json;--compare-bandwidth;--timings;/work/main/build/ci/tests/out/11_queue_compute_timings.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 40.8 ms
particle update: 256 invocations per workgroup, 990 SP...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_queues_equal" classname="11_particles_queues_equal" time="0.412121" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /usr/bin/cmake;-E;compare_files;/work/main/build/ci/tests/out/11_queue_graphics.json;/work/main/build/ci/tests/out/11_queue_compute.json
---- exit: 0
---- stdout:

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_queue_compute_integrate" classname="11_particles_queue_compute_integrate" time="0.829219" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;50;--dt;0.02;--update-queue;compute;--integrator;verlet;--scene;/work/main/tests/data/particles/everything.json;--dump-particles;/work/main/build/ci/tests/out/11_queue_int.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/everything.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 256 from 2 emitter(s), integrator verlet, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: compiled in (forces.attractor)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.2 ms
particle update: 256 invocations per workgroup, 1005 SPIR-V instructions, 0.0 MiB of particles
particle update: on the dedicated compute family 2: its...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_queue_compute_occlusion" classname="11_particles_queue_compute_occlusion" time="0.912987" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;128x128;--frames;4;--dt;0.05;--update-queue;compute;--scene;/work/main/tests/data/particles/occlusion.json;--output-float;/work/main/build/ci/tests/out/11_queue_occlusion.pfm;--hdr-format;rgba32f;--tonemap;none
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/occlusion.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 3 from 3 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 128x128, headless
1 pipeline(s) built for 1 variant(s) of the plan in 53.5 ms
particle update: 256 invocations per workgroup, 944 SPIR-V instructions, 0.0 MiB of partic...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_bad_queue" classname="11_particles_bad_queue" time="0.215069" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--update-queue;async
---- exit: 2
---- stdout:

---- stderr:
11_compute_particles: error: --update-queue expects graphics or compute, got 'async'

usage: 11_compute_particles [options]
Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write G...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_occlusion" classname="11_particles_occlusion" time="0.773839" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;128x128;--frames;4;--dt;0.05;--scene;/work/main/tests/data/particles/occlusion.json;--output-float;/work/main/build/ci/tests/out/11_occlusion.pfm;--hdr-format;rgba32f;--tonemap;none
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/occlusion.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 3 from 3 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 128x128, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.3 ms
particle update: 256 invocations per workgroup, 944 SPIR-V instructions, 0.0 MiB of particles
particle update: on the g...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_occlusion_msaa" classname="11_particles_occlusion_msaa" time="0.746754" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;128x128;--frames;4;--dt;0.05;--scene;/work/main/tests/data/particles/occlusion.json;--output-float;/work/main/build/ci/tests/out/11_occlusion4.pfm;--hdr-format;rgba32f;--msaa;4
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/occlusion.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 3 from 3 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: left out (no forces.gravity, or zero)
  drag: left out (no forces.drag, or zero)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 128x128, headless
1 pipeline(s) built for 1 variant(s) of the plan in 43.2 ms
particle update: 256 invocations per workgroup, 944 SPIR-V instructions, 0.0 MiB of particles
particle update: on the graphi...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_count_0" classname="11_particles_count_0" time="0.80569" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;3;--dt;0.02;--particles;0;--workgroup;64;--timings;/work/main/build/ci/tests/out/11_count_0.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 0 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  no particles: no update, no draw
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 15.0 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 114.1 ms
wrote /work/main/build/ci/tests/out/11_count_0.json
frames rendered: 3

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_count_1" classname="11_particles_count_1" time="1.03388" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;3;--dt;0.02;--particles;1;--workgroup;64;--timings;/work/main/build/ci/tests/out/11_count_1.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 1 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 15.0 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 113.3 ms
particle update: 64 invocations per workgroup, 97...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_count_257" classname="11_particles_count_257" time="0.869199" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;3;--dt;0.02;--particles;257;--workgroup;64;--timings;/work/main/build/ci/tests/out/11_count_257.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 257 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 14.1 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 113.8 ms
particle update: 64 invocations per workgro...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_count_1048576" classname="11_particles_count_1048576" time="0.891927" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;3;--dt;0.02;--particles;1048576;--workgroup;64;--timings;/work/main/build/ci/tests/out/11_count_1048576.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 1048576 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 14.5 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.546 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 112.6 ms
particle update: 64 invocations...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_default" classname="11_particles_default" time="0.939976" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;320x180;--frames;30;--dt;0.033;--output;/work/main/build/ci/tests/out/11_default.png;--output-float;/work/main/build/ci/tests/out/11_default.pfm
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 65536 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 320x180, headless
environment light: 256x128, maps built in 14.9 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.546 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 111.1 ms
particle u...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_default_finite" classname="11_particles_default_finite" time="0.211731" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/pbr_reference;--finite;/work/main/build/ci/tests/out/11_default.pfm;1e4
---- exit: 0
---- stdout:
320x180 pixels, 0 channel(s) not finite or negative, largest luminance 298.744 (bound 10000)
finite ok

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_points" classname="11_particles_points" time="0.904039" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;10;--dt;0.03;--scene;/work/main/tests/data/particles/points.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/particles/points.json: 1 objects, 1 meshes (2 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 5000 from 1 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, AoS, drawn as points
  gravity: compiled in (forces.gravity)
  drag: left out (no forces.drag, or zero)
  attractor: left out (no forces.attractor, or zero strength)
  ground: left out (no forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 42.3 ms
particle update: 256 invocations per workgroup, 928 SPIR-V instructions, 0.2 MiB of particles
particle update: on the graphics queue (family 0), in the frame's command buffer; buffer barriers order it with the draw
frames rendered: 10

---...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_compare_bandwidth" classname="11_particles_compare_bandwidth" time="0.886518" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;3;--particles;65536;--compare-bandwidth;--timings;/work/main/build/ci/tests/out/11_bandwidth.json
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 65536 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 14.0 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.548 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 110.3 ms
particle update: 256 invocations per workgro...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_print_plan" classname="11_particles_print_plan" time="0.294011" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--scene;/work/main/tests/data/particles/everything.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials, multisampling
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compile...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_print_plan_absent" classname="11_particles_print_plan_absent" time="0.293935" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--scene;/work/main/tests/data/particles/projectile.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials, multisampling
particles: 4 from 1 emitter(s), integrator exact, 1 substep(s) per frame at least, steps of at most 0.1 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: left out (no forces.d...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_quality_high" classname="11_particles_quality_high" time="0.294252" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--quality;high;--scene;/work/main/tests/data/particles/everything.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 4 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials
particles: 256 from 2 emitter(s), integrator verlet, 2 substep(s) per frame at least, steps of at most 0.008333 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_quality_low" classname="11_particles_quality_low" time="0.292659" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--quality;low;--scene;/work/main/tests/data/particles/everything.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 1 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials, multisampling
particles: 256 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.03333 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
 ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_quality_exact_kept" classname="11_particles_quality_exact_kept" time="0.290485" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--quality;reference;--scene;/work/main/tests/data/particles/projectile.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 64 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials
particles: 4 from 1 emitter(s), integrator exact, 1 substep(s) per frame at least, steps of at most 0.002083 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: left out (...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_quality_flag_wins" classname="11_particles_quality_flag_wins" time="0.2928" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--print-plan;--quality;reference;--integrator;euler;--scene;/work/main/tests/data/particles/everything.json
---- exit: 0
---- stdout:
plan: 1 variant(s)
  every draw: 0 point light(s), 0 spot light(s), 0 directional light(s); tone map aces; 64 sample(s) per pixel
  variant 0: textures: none; opaque; fragment shader 115 instructions
    asked for by 1: objects[0] objects[0] (material objects[0])
  uber shader: 723 instructions
  absent, so they cost nothing: point lights, spot lights, directional lights, environment light (irradiance, prefiltered map, BRDF table), ambient light, environment background, base colour texture, metallic-roughness texture, normal texture (normal mapping), occlusion texture, emissive texture, alpha mask, alpha blending, emission, double-sided materials
particles: 256 from 2 emitter(s), integrator euler, 2 substep(s) per frame at least, steps of at most 0.002083 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravit...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_pass" classname="11_particles_pass" time="0.890113" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--size;160x90;--frames;4;--dt;0.05;--particles;4096;--output;/work/main/build/ci/tests/out/11_pass.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 160x90, headless
environment light: 256x128, maps built in 15.4 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 113.1 ms
particle update: 256 invocations per workgroup, 979 SPIR-V in...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_dynamic" classname="11_particles_dynamic" time="0.891106" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--size;160x90;--frames;4;--dt;0.05;--particles;4096;--dynamic-rendering;--output;/work/main/build/ci/tests/out/11_particles_dynamic.png;--headless;--validation;strict
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 160x90, headless
environment light: 256x128, maps built in 13.9 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.544 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 112.9 ms
particle update: 256 invocat...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_bad_integrator" classname="11_particles_bad_integrator" time="0.213834" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/particles/bad_integrator.json;--output;/work/main/build/ci/tests/out/11_bad_integrator.png
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: scene /work/main/tests/data/particles/bad_integrator.json: particles.integrator: unknown integrator "leapfrog" (euler, semi-implicit, verlet, rk4 or exact)

</system-out>
	</testcase>
	<testcase name="11_particles_bad_exact_attractor" classname="11_particles_bad_exact_attractor" time="0.215399" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/particles/bad_exact_attractor.json;--output;/work/main/build/ci/tests/out/11_bad_exact_attractor.png
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: scene /work/main/tests/data/particles/bad_exact_attractor.json: particles.integrator: "exact" has a closed form for constant gravity and drag only, and the scene has an attractor

</system-out>
	</testcase>
	<testcase name="11_particles_bad_life" classname="11_particles_bad_life" time="0.215181" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles;asan"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/particles/bad_life.json;--output;/work/main/build/ci/tests/out/11_bad_life.png
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: scene /work/main/tests/data/particles/bad_life.json: particles.emitters[0].life: the longest life is shorter than the shortest

</system-out>
	</testcase>
	<testcase name="11_particles_bad_no_emitter" classname="11_particles_bad_no_emitter" time="0.211528" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/particles/bad_no_emitter.json;--output;/work/main/build/ci/tests/out/11_bad_no_emitter.png
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: scene /work/main/tests/data/particles/bad_no_emitter.json: particles: particles need at least one emitter

</system-out>
	</testcase>
	<testcase name="11_particles_bad_restitution" classname="11_particles_bad_restitution" time="0.213237" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--scene;/work/main/tests/data/particles/bad_restitution.json;--output;/work/main/build/ci/tests/out/11_bad_restitution.png
---- exit: 1
---- stdout:

---- stderr:
11_compute_particles: error: scene /work/main/tests/data/particles/bad_restitution.json: particles.forces.ground.restitution: must be in [0, 1], got 1.5

</system-out>
	</testcase>
	<testcase name="11_particles_too_many" classname="11_particles_too_many" time="0.80272" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--particles;268435456;--output;/work/main/build/ci/tests/out/11_too_many.png
---- exit: 1
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 268435456 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 13.2 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 112.7 ms

---- stderr:
11_compute_particles: error: --particles 268435456: the ...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_bad_workgroup" classname="11_particles_bad_workgroup" time="0.802397" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--particles;16;--workgroup;100000
---- exit: 2
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 16 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
environment light: 256x128, maps built in 14.7 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.544 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 112.9 ms

---- stderr:
11_compute_particles: error: --workgroup 100000: NVIDIA H100 80GB HBM3 allows 1 to 1024 invocations (maxCo...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_bad_layout" classname="11_particles_bad_layout" time="0.21367" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--layout;soaa
---- exit: 2
---- stdout:

---- stderr:
11_compute_particles: error: --layout expects soa or aos, got 'soaa'

usage: 11_compute_particles [options]
Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU f...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_bad_integrator_flag" classname="11_particles_bad_integrator_flag" time="0.215418" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--integrator;leapfrog
---- exit: 2
---- stdout:

---- stderr:
11_compute_particles: error: unknown integrator "leapfrog" (euler, semi-implicit, verlet, rk4 or exact)

usage: 11_compute_particles [options]
Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FIL...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_exact_with_attractor" classname="11_particles_exact_with_attractor" time="0.211081" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--scene;/work/main/tests/data/particles/everything.json;--integrator;exact
---- exit: 2
---- stdout:

---- stderr:
11_compute_particles: error: --integrator exact: the scene has an attractor, and only constant gravity and drag have a closed form

usage: 11_compute_particles [options]
Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-floa...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_dump_every_alone" classname="11_particles_dump_every_alone" time="0.212768" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--dump-every;5
---- exit: 2
---- stdout:

---- stderr:
11_compute_particles: error: --dump-every needs --dump-particles

usage: 11_compute_particles [options]
Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.

options:
  --help                    print this text and exit
  --validation off|on|strict  Khronos validation with synchronization validation (default on); strict: any message exits 3
  --device INDEX            use physical device INDEX (default: the best score)
  --headless                render offscreen, no window (default without a display)
  --frames N                render N frames, then exit (windowed: until closed; headless: 1)
  --size WxH                framebuffer size in pixels
  --output FILE.png         write the last frame as 8-bit sRGB PNG
  --output-float FILE.pfm   write the last frame's linear colour as float32 PFM
  --timings FILE.json       write GPU pass times and CPU fram...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_guide_no_lights" classname="11_particles_guide_no_lights" time="0.675084" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;64x48;--frames;2;--dt;0.02;--brdf;guide;--scene;/work/main/tests/data/scenes/plan_no_lights.json
---- exit: 0
---- stdout:
scene /work/main/tests/data/scenes/plan_no_lights.json: 1 objects, 1 meshes (3968 triangles), 1 materials, 0 images, 0 lights, ambient light
particles: 0 from 0 emitter(s), integrator semi-implicit, 1 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  no particles: no update, no draw
11_compute_particles on NVIDIA H100 80GB HBM3, 64x48, headless
1 pipeline(s) built for 1 variant(s) of the plan in 61.9 ms
frames rendered: 2

---- stderr:

</system-out>
	</testcase>
	<testcase name="11_particles_overlay" classname="11_particles_overlay" time="1.05649" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;320x180;--particles;4096;--update-queue;compute;--frames;4;--overlay;on;--output;/work/main/build/ci/tests/out/11_overlay.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 320x180, headless
environment light: 256x128, maps built in 14.1 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 112.0 ms
particle update: 256 invocatio...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_overlay_off" classname="11_particles_overlay_off" time="0.880747" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/bin/11_compute_particles;--headless;--validation;strict;--size;320x180;--particles;4096;--update-queue;compute;--frames;4;--overlay;off;--output;/work/main/build/ci/tests/out/11_overlay_off.png
---- exit: 0
---- stdout:
scene /tmp/tmp.4Dv7H0mL1g/build/assets/scenes/particles.json: 26 objects, 2 meshes (3970 triangles), 26 materials, 3 images, 4 lights, an environment image
particles: 4096 from 2 emitter(s), integrator semi-implicit, 2 substep(s) per frame at least, steps of at most 0.01667 s, SoA, drawn as billboards
  gravity: compiled in (forces.gravity)
  drag: compiled in (forces.drag &gt; 0)
  attractor: left out (no forces.attractor, or zero strength)
  ground: compiled in (forces.ground)
11_compute_particles on NVIDIA H100 80GB HBM3, 320x180, headless
environment light: 256x128, maps built in 14.3 ms; GPU ms: irradiance 0.034 (64 samples), BRDF table 0.038 (256), prefiltered 0.545 (256)
2 pipeline(s) built for 2 variant(s) of the plan in 109.7 ms
particle update: 256 invo...
[This part of the test output was removed since it exceeds the threshold of 1024 bytes.]
</system-out>
	</testcase>
	<testcase name="11_particles_overlay_drawn" classname="11_particles_overlay_drawn" time="0.211947" status="run">
		<properties>
			<property name="cmake_labels" value="11_compute_particles"/>
		</properties>
		<system-out>---- command: /work/main/build/ci/tests/imgcheck;differ;/work/main/build/ci/tests/out/11_overlay.png;/work/main/build/ci/tests/out/11_overlay_off.png;8;0.05
---- exit: 0
---- stdout:
differ: 53658 of 57600 pixels differ by more than 8 (at least 2880 wanted)

---- stderr:

</system-out>
	</testcase>
	<testcase name="docs_output_10_print_plan" classname="docs_output_10_print_plan" time="0.205525" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;docs"/>
		</properties>
		<system-out>printed_output: /work/main/docs/data/outputs/10_pbr_print_plan.txt is what the program prints
</system-out>
	</testcase>
	<testcase name="docs_output_10_default_scene" classname="docs_output_10_default_scene" time="0.105801" status="run">
		<properties>
			<property name="cmake_labels" value="10_pbr;docs"/>
		</properties>
		<system-out>printed_output: /work/main/docs/data/outputs/10_pbr_default_scene.json is what the program prints
</system-out>
	</testcase>
</testsuite>
