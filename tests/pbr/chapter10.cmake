# Chapter 10: the double-precision reference, the white furnace, glTF texel paths, bad scenes.
set(ch10 $<TARGET_FILE:10_pbr>)
add_executable(pbr_reference pbr/reference.cpp)
target_link_libraries(pbr_reference PRIVATE vkt::pbr vkt_warnings)
add_executable(tonemap_reference pbr/tonemap_reference.cpp)
target_link_libraries(tonemap_reference PRIVATE vkt::pbr vkt_warnings)
add_executable(ibl_reference pbr/ibl_reference.cpp)
target_link_libraries(ibl_reference PRIVATE vkt::pbr vkt_warnings Threads::Threads)
set(VKT_SCENES "${PROJECT_SOURCE_DIR}/assets/scenes")
set(VKT_TEST_SCENES "${CMAKE_CURRENT_SOURCE_DIR}/data/scenes")

# The environment light's ground truth in double (the accuracy benchmark's reference for the
# environment's sample counts): its closed form against quadrature, its estimators against
# environments whose integrals are known, A and B each against a second integration method.
vkt_test(10_ibl_reference_self_check LABEL 10_pbr CMD $<TARGET_FILE:ibl_reference> --self-check
         STDOUT_HAS "self-check ok")
vkt_test(10_ibl_reference_refuses_lights LABEL 10_pbr EXIT 1 CMD $<TARGET_FILE:ibl_reference>
         ${VKT_SCENES}/default.json 8x8 2 ${VKT_TEST_OUT}/ibl_a.pfm ${VKT_TEST_OUT}/ibl_b.pfm
         STDERR_HAS "ibl_reference: .*default.json: the scene has lights")

# The default scene (the sphere grid and the textured glTF panel) against the reference, within a
# tolerance from the fp32 arithmetic of the shading (pbr.frag, include/brdf_functions.glsl). One
# light's term in one channel depends on some 120 operations: four normalizations (N and V once
# per fragment, L per light, H in cookTorranceUnit: a 3-term dot product, an inversesqrt and a
# multiply each), five dot products and |N x H|^2, the falloff (a length, its square, a
# reciprocal), the spot's cone, D, V, Fresnel, the diffuse term and the sum. Each is within its
# precision in Vulkan: u = 2^-24 relative for an add or a multiply, 4u for inversesqrt (2 ulp), 5u
# for a division (2.5 ulp), about 9u for sqrt (1 / inversesqrt). Where no subtraction amplifies
# them, each enters the result once, and their worst case adds up to about 160u = 9.7e-6 (B); the
# sum of the lights and the ambient, all positive, adds at most 5u. The inputs have what the skip
# rules leave them: the position moves the result by at most half the tolerance (the sub-pixel
# rule), the normal, which fp32 turns by well under 1e-6 rad, by under a tenth. So the tolerance T
# needs T >= B + T/2 + T/10, T >= 2.4e-5: 3e-5. Of the subtractions that amplify, a dot product
# near 0 is skipped by the normal rule; the spot's cone scales the error of its cosine by
# 1 / (t (cos 15 - cos 30)), which the roundings, far from their worst case, keep inside.
# The sub-pixel rule's grid: on lavapipe 12 bits (render_and_check.sh's --lavapipe-subpixel-bits),
# since it interpolates from the vertices' float window coordinates, which the fp32 vertex
# transform gives to a few ulp of 480 pixels, about 2^-13 pixel, half a step of a 12-bit grid; on
# a device that interpolates from the snapped positions, its subPixelPrecisionBits (8), which at
# this tolerance skips most of the spheres. Measured: on lavapipe the largest error is under 5e-6
# (about 80u, against the worst case's 160u; 1026 pixels compared); on an NVIDIA H200 8.6e-6 (244
# pixels; with a 12-bit grid there, 1216 channels fail by up to 2.1e-4: its snapping is real). A
# Schlick exponent of 4 is off by 3.9e-4 on lavapipe, which a tolerance of 1e-3 lets through, and
# fails this check on both (10_pbr_reference_planted).
set(pbr_reference_fp32 --hdr-format rgba32f --check --tolerance 3e-5 --lavapipe-subpixel-bits 12)
vkt_test(10_pbr_reference LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_reference ${pbr_reference_fp32}
         STDOUT_HAS "reference ok" "tolerance 3e-05")
# The tolerance catches a plausible bug: a Schlick exponent of 4, planted in a copy of the shaders
# (tests/tools/pbr_reference_planted.py), fails the same check; the copy without it passes.
add_test(NAME 10_pbr_reference_planted COMMAND ${VKT_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/pbr_reference_planted.py"
         "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10} $<TARGET_FILE:pbr_reference>
         ${VKT_SCENES}/default.json "${PROJECT_SOURCE_DIR}/shaders" "${PROJECT_BINARY_DIR}/shaders"
         "${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}" ${pbr_reference_fp32})
set_tests_properties(10_pbr_reference_planted PROPERTIES LABELS "10_pbr" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\n1 of 1 planted bugs caught. the copy without one passes"
  ENVIRONMENT "XDG_RUNTIME_DIR=${VKT_TEST_RUNTIME_DIR};MESA_SHADER_CACHE_DISABLE=true;VK_DRIVER_FILES=${VKT_LAVAPIPE_ICD}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")

# The white furnace: perfectly reflective metal spheres (F0 = 1) at five roughnesses under a
# constant white environment are never brighter than it; the output names the energy each loses.
vkt_test(10_pbr_furnace LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_TEST_SCENES}/furnace.json ${VKT_TEST_OUT}/10_furnace --hdr-format rgba32f --check --furnace 1
         STDOUT_HAS "roughness 1.00 metallic 1.00: mean 0\\.[0-9]+ .*the directional albedo in double" "furnace ok")
# Two-sided: a BRDF table starved of samples (4) loses energy the double albedo says is there.
vkt_test(10_pbr_furnace_too_dark LABEL 10_pbr EXIT 1 CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_TEST_SCENES}/furnace.json ${VKT_TEST_OUT}/10_furnace_dark --hdr-format rgba32f
         --lut-samples 4 --check --furnace 1 STDOUT_HAS "darker than the directional albedo allows")
# The same shading in the default RGBA16F target, and with 4x MSAA: the reference still holds
# where an fp16 value can (2^-11 relative rounding); 4x MSAA runs clean.
vkt_test(10_pbr_reference_fp16 LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_reference16 --check --tolerance 2e-3
         STDOUT_HAS "reference ok")
# The tone maps against their definitions in double (tests/pbr/tonemap_reference.cpp): each ACES
# operator's 8-bit image (the two fits and the transforms themselves in float) within one step of
# the same computation in double on the float read-back (rounding and the sRGB encoding's float
# error, no more); Reinhard, PBR Neutral and the clamp of --tonemap none the same way; and Hill's
# fit within 14 steps of the ACES transforms on a bright scene. The 14 is a regression threshold,
# not a bound: Hill publishes no error against the transforms, and 11.4 is measured here. The
# double transforms themselves are checked against values others published: 34 nodes of a LUT the
# Academy's CTL rendered, and OpenColorIO's unit test (tests/data/aces_published.csv).
set(tonemap ${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_tonemap.sh ${ch10} $<TARGET_FILE:tonemap_reference>)
vkt_test(10_tonemap_reference_self_check LABEL 10_pbr CMD $<TARGET_FILE:tonemap_reference> --self-check
         STDOUT_HAS "self-check ok")
vkt_test(10_pbr_tonemap_filmic LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_tonemap_filmic
         1.5 aces --against filmic --max-step 1 STDOUT_HAS "against filmic in double")
vkt_test(10_pbr_tonemap_fitted LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_tonemap_fitted
         1.5 aces-fitted --against fitted --max-step 1 STDOUT_HAS "against fitted in double")
vkt_test(10_pbr_tonemap_aces_reference LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/environment.json
         ${VKT_TEST_OUT}/10_tonemap_reference 1.5 aces-reference --against aces --max-step 1 STDOUT_HAS "against aces in double")
vkt_test(10_pbr_tonemap_aces_reference_sun LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/hard/sun_fp16.json
         ${VKT_TEST_OUT}/10_tonemap_sun 1.0 aces-reference --against aces --max-step 1 STDOUT_HAS "against aces in double")
vkt_test(10_tonemap_reference_published LABEL 10_pbr CMD $<TARGET_FILE:tonemap_reference> --published
         ${PROJECT_SOURCE_DIR}/tests/data/aces_published.csv STDOUT_HAS "35 published values .*: 0 outside their tolerance")
foreach(c "reinhard;reinhard" "neutral;neutral" "none;clamp")
  list(GET c 0 t)
  list(GET c 1 against)
  vkt_test(10_pbr_tonemap_${t}_reference LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/environment.json
           ${VKT_TEST_OUT}/10_tonemap_${t}_ref 1.5 ${t} --against ${against} --max-step 1 STDOUT_HAS "against ${against} in double")
endforeach()
vkt_test(10_pbr_tonemap_fitted_near_aces LABEL 10_pbr CMD ${tonemap} ${VKT_SCENES}/environment.json
         ${VKT_TEST_OUT}/10_tonemap_aces 1.5 aces-fitted --against aces --max-step 14 STDOUT_HAS "against aces in double")
vkt_test(10_pbr_msaa LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 320x180 --msaa 4
         --output ${VKT_TEST_OUT}/10_msaa.png STDOUT_HAS "wrote .*10_msaa.png")
# 4x MSAA takes effect and changes little else: against the default scene's frame at 1x
# (10_pbr_default) at least 1% of pixels differ (the edges: a sample count that never reached the
# pipeline would give none) and at most 5% by more than 2 steps (a broken resolve would change the
# interiors too). Both are regression thresholds: 6.5% and 2.9% are measured.
vkt_test(10_pbr_msaa_changes_edges LABEL 10_pbr CMD $<TARGET_FILE:imgcheck> differ ${VKT_TEST_OUT}/10_msaa.png
         ${VKT_TEST_OUT}/10_default.png 0 0.01)
vkt_test(10_pbr_msaa_keeps_interiors LABEL 10_pbr CMD $<TARGET_FILE:imgcheck> compare ${VKT_TEST_OUT}/10_msaa.png
         ${VKT_TEST_OUT}/10_default.png 2 0.05)
set_tests_properties(10_pbr_msaa_changes_edges 10_pbr_msaa_keeps_interiors PROPERTIES DEPENDS "10_pbr_msaa;10_pbr_default")
# The chapter's default run: its float read-back is finite everywhere (and the reference agrees).
vkt_test(10_pbr_default LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 320x180
         --output ${VKT_TEST_OUT}/10_default.png --output-float ${VKT_TEST_OUT}/10_default.pfm
         STDOUT_HAS "26 objects" "wrote .*10_default.pfm")
vkt_test(10_pbr_default_finite LABEL 10_pbr CMD $<TARGET_FILE:pbr_reference> --finite ${VKT_TEST_OUT}/10_default.pfm 1e3
         STDOUT_HAS "finite ok")
set_tests_properties(10_pbr_default_finite PROPERTIES DEPENDS 10_pbr_default)
# --model: a glTF alone in the default scene's light; tone maps; an environment light.
vkt_test(10_pbr_model_gltf LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x120
         --model ${PROJECT_SOURCE_DIR}/assets/models/panel.gltf STDOUT_HAS "1 objects, 1 meshes \\(2 triangles\\), 1 materials, 3 images")
# The same panel as one binary .glb (images in buffer views) draws the same pixels.
foreach(m gltf glb)
  vkt_test(10_pbr_panel_${m} LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x120
           --model ${PROJECT_SOURCE_DIR}/assets/models/panel.${m} --output ${VKT_TEST_OUT}/10_panel_${m}.png)
endforeach()
vkt_test(10_pbr_glb_equals_gltf LABEL 10_pbr CMD $<TARGET_FILE:imgcheck> compare ${VKT_TEST_OUT}/10_panel_gltf.png
         ${VKT_TEST_OUT}/10_panel_glb.png 0 0)
set_tests_properties(10_pbr_glb_equals_gltf PROPERTIES DEPENDS "10_pbr_panel_gltf;10_pbr_panel_glb")
vkt_test(10_pbr_model_obj LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x120
         --model ${PROJECT_SOURCE_DIR}/assets/models/torus.obj STDOUT_HAS "1 objects, 1 meshes")
foreach(t none reinhard aces neutral)
  vkt_test(10_pbr_tonemap_${t} LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 96x54 --tonemap ${t}
           --output ${VKT_TEST_OUT}/10_tonemap_${t}.png)
endforeach()
vkt_test(10_pbr_bad_tonemap LABEL 10_pbr EXIT 2 CMD ${ch10} --tonemap filmic STDERR_HAS "unknown tone map \"filmic\"")
vkt_test(10_pbr_bad_hdr_format LABEL 10_pbr EXIT 2 CMD ${ch10} --hdr-format rgb8 STDERR_HAS "--hdr-format expects rgba16f or rgba32f")
vkt_test(10_pbr_bad_msaa LABEL 10_pbr EXIT 2 CMD ${ch10} --headless --msaa 3 STDERR_HAS "--msaa 3: .* offers")
vkt_test(10_pbr_scene_and_model LABEL 10_pbr EXIT 2 CMD ${ch10} --scene a.json --model b.obj STDERR_HAS "exclude each other")
vkt_test(10_pbr_environment LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x90
         --scene ${VKT_TEST_SCENES}/furnace.json --irradiance-samples 64 --prefilter-samples 64 --lut-samples 64
         STDOUT_HAS "environment light: 1x1, maps built")
vkt_test(10_pbr_bad_million_lights LABEL 10_pbr EXIT 1 CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/million_lights.sh" ${ch10}
         ${VKT_TEST_OUT}/10_million_lights.json --headless --validation strict --size 64x48 --output ${VKT_TEST_OUT}/10_million.png
         STDERR_HAS "^10_pbr: error: scene .*10_million_lights.json: lights: 1000000 lights; at most 1024 are supported"
         STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/10_million.png)
vkt_test(10_pbr_bad_environment LABEL 10_pbr EXIT 1 CMD ${ch10} --headless --validation strict --size 64x48
         --scene ${VKT_TEST_SCENES}/bad_environment.json STDERR_HAS "^10_pbr: error: environment .*truncated_rle.hdr: truncated" STDERR_LINES_MAX 1)
vkt_test(10_pbr_unknown_key_warns LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 64x48
         --scene ${VKT_TEST_SCENES}/warn_unknown_key.json STDERR_HAS "warning: scene .*: objects\\[0\\]: unknown key \"colour\" ignored")

# Bad scenes and models: one line naming the file and the field, exit 1, no output written.
foreach(c
    "bad_syntax.json|parse error at line 3, column 22"
    "bad_unknown_material.json|objects\\[2\\].material: unknown material \"gold\""
    "bad_unknown_shape.json|objects\\[0\\].shape: unknown shape \"torus\""
    "bad_missing_model.json|objects\\[0\\].model: model .*no_such_model.gltf: no such file"
    "bad_missing_texture.json|materials.m.baseColorTexture: image .*no_such_texture.png: no such file"
    "bad_negative_roughness.json|objects\\[0\\].material.roughness: must be in \\[0, 1\\], got -0.2"
    "bad_nan.json|parse error at line 1, column 50"
    "bad_infinite.json|number overflow parsing '1e999'"
    "bad_light_type.json|lights\\[0\\].type: expected point, spot or directional"
    "bad_zero_scale.json|objects\\[0\\].scale: must be in"
    "bad_camera.json|camera: position and target are the same point"
    "bad_gltf_buffer.json|objects\\[0\\].model: model .*bad_missing_buffer.gltf: File not found"
    "bad_gltf_index.json|meshes\\[0\\].primitives\\[0\\].indices: index 7 at position 2 is out of range \\(3 vertices\\)"
    "bad_background_kind.json|background: expected \"environment\", \"color\" or \\[r, g, b\\], got \"sky\""
    "bad_background_no_environment.json|background: \"environment\" needs the scene's \"environment\", and it has none"
    "bad_background_colour.json|background: expected an array of 3 numbers, got an array of 2 element"
    "bad_background_negative.json|background\\[1\\]: must be in \\[0, 1e\\+06\\], got -1"
    )
  string(REPLACE "|" ";" c "${c}")
  list(GET c 0 file)
  list(GET c 1 message)
  string(REPLACE ".json" "" case "${file}")
  vkt_test(10_pbr_${case} LABEL 10_pbr EXIT 1 CMD ${ch10} --headless --validation strict --size 64x48
           --scene ${VKT_TEST_SCENES}/${file} --output ${VKT_TEST_OUT}/10_${case}.png
           STDERR_HAS "^10_pbr: error: .*${file}.*${message}" STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/10_${case}.png)
endforeach()
foreach(c
    "bad_skin.gltf|skins: skinned meshes are not supported"
    "bad_morph.gltf|meshes\\[0\\].primitives\\[0\\]: morph targets are not supported"
    "bad_required_extension.gltf|extensionsRequired: the extension KHR_draco_mesh_compression is required"
    "bad_accessor_count.gltf|accessors\\[0\\]: 300 elements from offset 0 run past the end of its buffer view"
    "bad_index_range.gltf|index 7 at position 2 is out of range")
  string(REPLACE "|" ";" c "${c}")
  list(GET c 0 file)
  list(GET c 1 message)
  string(REPLACE ".gltf" "" case "${file}")
  vkt_test(10_pbr_model_${case} LABEL 10_pbr EXIT 1 CMD ${ch10} --headless --validation strict --size 64x48
           --model ${VKT_TEST_SCENES}/${file} STDERR_HAS "^10_pbr: error: model .*${file}: (.*: )?${message}" STDERR_LINES_MAX 1)
endforeach()

# Hard cases (docs/numerics.md): each renders with a finite float read-back and a bounded maximum
# luminance, in RGBA16F (where the clamp to 65504 keeps a sun-strength highlight from becoming
# infinity) and in RGBA32F (where the bound is the roughness floor's peak, 1 / (pi alpha^2) times
# the light: below 1e5 for these scenes, 1e10 for the sun).
foreach(sc grazing light_on_surface mirror_highlight sun_fp16 normal_away degenerate)
  foreach(f "rgba16f;65504" "rgba32f;1e5")
    list(GET f 0 format)
    list(GET f 1 bound)
    if(sc STREQUAL "sun_fp16" AND format STREQUAL "rgba32f")
      set(bound 1e10) # a 1e5 W/m^2 sun times the floor's peak: about 2e9, stored as it is
    endif()
    vkt_test(10_pbr_hard_${sc}_${format} LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
             $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/hard/${sc}.json ${VKT_TEST_OUT}/10_hard_${sc}_${format} ${bound}
             --hdr-format ${format} STDOUT_HAS "finite ok")
  endforeach()
endforeach()
# The guide's unguarded functions on the same mirror: N.H = 1 at the centre pixel, 0 / 0 there.
vkt_test(10_pbr_hard_mirror_highlight_guide LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/hard/mirror_highlight.json ${VKT_TEST_OUT}/10_hard_guide 1e5
         --hdr-format rgba32f --brdf guide STDOUT_HAS "3 channel\\(s\\) not finite" "render_finite: not finite, as expected")
set_tests_properties(10_pbr_hard_mirror_highlight_guide PROPERTIES ENVIRONMENT_MODIFICATION "VKT_EXPECT_NOT_FINITE=set:1")

# glTF texel paths: the committed panel (made by scripts/make_assets.py) with a base-colour, a
# metallic-roughness and a normal texture, each in four uniform quadrants, against the reference;
# then the panel with each texture taken away must fail the same check, so each path is proven read.
vkt_test(10_pbr_gltf_panel LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_TEST_SCENES}/panel.json ${VKT_TEST_OUT}/10_panel --hdr-format rgba32f
         STDOUT_HAS "compared [0-9]+ pixels, [0-9]+ of them textured" "reference ok")
foreach(v no_basecolor no_mr no_normal)
  vkt_test(10_pbr_gltf_panel_${v}_fails LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_and_check.sh" ${ch10}
           $<TARGET_FILE:pbr_reference> ${VKT_TEST_SCENES}/panel_${v}.json ${VKT_TEST_OUT}/10_panel_${v} --hdr-format rgba32f
           --check --expect ${VKT_TEST_SCENES}/panel.json EXIT 1 STDOUT_HAS "FAIL: [0-9]+ channel\\(s\\) outside the tolerance")
endforeach()

# Real and broken glTF files from Debian's assimp-testmodels: each renders clean or is refused in one line.
if(EXISTS /usr/share/assimp/models/glTF2)
  vkt_test(10_pbr_gltf_sweep LABEL 10_pbr system_models CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/gltf_sweep.sh" ${ch10}
           /usr/share/assimp/models/glTF2 ${VKT_TEST_OUT}/10_sweep STDOUT_HAS "glTF sweep: [0-9]+ rendered, [0-9]+ refused with one line, 0 bad")
endif()

# ---- Effects on demand (docs/effects-on-demand.md) ----
# The printed plan of the default scene: two variants (25 spheres share one), and what is absent.
vkt_test(10_pbr_print_plan LABEL 10_pbr CMD ${ch10} --print-plan
         STDOUT_HAS "plan: 2 variant\\(s\\)" "every draw: 2 point light\\(s\\) \\(lights\\[1\\], lights\\[2\\]\\), 1 spot light\\(s\\) \\(lights\\[3\\]\\), 1 directional light\\(s\\) \\(lights\\[0\\]\\), ambient light"
                    "variant 0: textures: none; opaque; fragment shader [0-9]+ instructions" "asked for by 25: objects\\[0\\]"
                    "variant 1: textures: base colour, metallic-roughness, normal; opaque" "uber shader: [0-9]+ instructions"
                    "absent, so they cost nothing: environment light.*alpha mask, alpha blending, emission, double-sided materials")
# A scene that asks for the same features twice builds one pipeline for them.
vkt_test(10_pbr_shared_variant LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 64x48
         STDOUT_HAS "2 pipeline\\(s\\) built for 2 variant\\(s\\) of the plan")
vkt_test(10_pbr_shared_variant_double_sided LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 64x48
         --scene ${VKT_TEST_SCENES}/plan_double_sided.json STDOUT_HAS "2 pipeline\\(s\\) built for 2 variant\\(s\\) of the plan")
# Specialized and uber agree on every test scene: 8-bit within 1, float within the bound that
# tests/pbr/uber_equal.sh derives (6e-5 relative, plus 2^-19 of the image's brightest tenth).
set(VKT_EFFECT_SCENES ${VKT_SCENES}/default.json ${VKT_SCENES}/environment.json ${VKT_TEST_SCENES}/panel.json
    ${VKT_TEST_SCENES}/furnace.json)
foreach(s environment_only one_directional eight_points textured foliage)
  list(APPEND VKT_EFFECT_SCENES ${VKT_SCENES}/effects/${s}.json)
endforeach()
foreach(s no_lights one_directional textures mask double_sided)
  list(APPEND VKT_EFFECT_SCENES ${VKT_TEST_SCENES}/plan_${s}.json)
endforeach()
foreach(s grazing light_on_surface mirror_highlight sun_fp16 normal_away degenerate)
  list(APPEND VKT_EFFECT_SCENES ${VKT_SCENES}/hard/${s}.json)
endforeach()
foreach(scene IN LISTS VKT_EFFECT_SCENES)
  get_filename_component(name "${scene}" NAME_WE)
  get_filename_component(dir "${scene}" DIRECTORY)
  get_filename_component(dir "${dir}" NAME)
  vkt_test(10_pbr_uber_equal_${dir}_${name} LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/uber_equal.sh" ${ch10}
           $<TARGET_FILE:imgcheck> $<TARGET_FILE:pbr_reference> ${scene} ${VKT_TEST_OUT}/10_uber_${dir}_${name}
           STDOUT_HAS "uber equal")
endforeach()
# The bound holds for what another conformant compiler may make of the source: the uber pipeline
# from pbr.frag with every dot and cross product contracted into fmas (an NVIDIA H100 put 3
# channels of plan_one_directional past the relative bound alone, next to the terminator).
set(uber_contracted ${ch10} $<TARGET_FILE:imgcheck> $<TARGET_FILE:pbr_reference> ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_BINARY_DIR}/shaders)
vkt_test(10_pbr_uber_equal_contracted LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/uber_contracted.sh" ${uber_contracted}
         ${VKT_TEST_SCENES}/plan_one_directional.json ${VKT_TEST_OUT}/10_uber_contracted 480x270 STDOUT_HAS "uber equal")
vkt_test(10_pbr_uber_equal_contracted_eight_points LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/uber_contracted.sh"
         ${uber_contracted} ${VKT_SCENES}/effects/eight_points.json ${VKT_TEST_OUT}/10_uber_contracted_eight 192x108
         STDOUT_HAS "uber equal")
# Without the terminator's absolute term (the bound before the H100 run: 2e-5 relative alone) the
# same images fail.
vkt_test(10_pbr_uber_equal_relative_only_fails LABEL 10_pbr EXIT 1 CMD $<TARGET_FILE:pbr_reference> --compare
         ${VKT_TEST_OUT}/10_uber_contracted-specialized.pfm ${VKT_TEST_OUT}/10_uber_contracted-uber.pfm 2e-5
         STDOUT_HAS "channels differ by more than 2e-05 relative")
set_tests_properties(10_pbr_uber_equal_relative_only_fails PROPERTIES DEPENDS 10_pbr_uber_equal_contracted)

# Under the sanitizers too (scripts/test.sh, the asan-smoke preset): the scene parser, the glTF
# loader on good and broken files, the HDR decoder, the plan and the specialized pipelines.
set_property(TEST 10_pbr_default 10_pbr_environment 10_pbr_model_gltf 10_pbr_panel_glb 10_pbr_bad_syntax
                  10_pbr_bad_unknown_material 10_pbr_bad_nan 10_pbr_bad_infinite 10_pbr_model_bad_index_range
                  10_pbr_model_bad_accessor_count 10_pbr_model_bad_skin 10_pbr_bad_environment 10_pbr_print_plan
                  10_pbr_gltf_sweep APPEND PROPERTY LABELS asan)

# --quality: every preset runs clean (the reference preset asks for more samples than lavapipe
# offers and gets its largest, 4); a bad name is a usage error.
# Each preset's sample counts reach the environment light's passes (a preset that set nothing
# would run medium's).
foreach(c "low;16;64;64" "medium;64;256;256" "high;256;256;256" "reference;1024;1024;1024")
  list(GET c 0 q)
  list(GET c 1 irradiance)
  list(GET c 2 table)
  list(GET c 3 prefiltered)
  vkt_test(10_pbr_quality_${q} LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 96x54 --quality ${q}
           --scene ${VKT_SCENES}/environment.json
           STDOUT_HAS "environment light: 256x128.*irradiance [0-9.]+ \\(${irradiance} samples\\), BRDF table [0-9.]+ \\(${table}\\), prefiltered [0-9.]+ \\(${prefiltered}\\)")
endforeach()
vkt_test(10_pbr_bad_quality LABEL 10_pbr EXIT 2 CMD ${ch10} --quality best
         STDERR_HAS "--quality expects low, medium, high or reference, got 'best'")

# Sample shading (chapter 06's minSampleShading) with 4x MSAA; without MSAA it is a usage error.
vkt_test(10_pbr_sample_shading LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x90 --msaa 4
         --sample-shading --output ${VKT_TEST_OUT}/10_sample_shading.png STDOUT_HAS "wrote .*10_sample_shading.png")
# ... and shades every sample: at least 3.5 times the fragment shader invocations of 1x (a
# pipeline statistics query). On a GPU that shades once per pixel under plain MSAA this catches a
# flag that never reached the pipeline; lavapipe shades every sample under plain 4x MSAA already
# (4.05 times 1x's count), so there it only shows that the count is right.
vkt_test(10_pbr_sample_shading_invocations LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/fragment_ratio.sh" ${ch10}
         3.5 --msaa 4 --sample-shading STDOUT_HAS "at least 3.5: ok")
vkt_test(10_pbr_sample_shading_without_msaa LABEL 10_pbr EXIT 2 CMD ${ch10} --headless --sample-shading
         STDERR_HAS "--sample-shading needs --msaa")

# The model's variants (--geometry, --fresnel) run clean, keep the mirror highlight finite, and a
# bad name is a usage error.
foreach(c "smith-ggx;schlick" "height-correlated;schlick" "height-correlated;exact" "schlick-ggx;exact")
  list(GET c 0 g)
  list(GET c 1 f)
  vkt_test(10_pbr_variant_${g}_${f} LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
           $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/hard/mirror_highlight.json ${VKT_TEST_OUT}/10_variant_${g}_${f} 1e5
           --hdr-format rgba32f --geometry ${g} --fresnel ${f} STDOUT_HAS "finite ok")
endforeach()
# The variants built from pbr.frag with other types or qualifiers: fp16 shading keeps every hard
# scene finite; precise and sample inputs run clean.
foreach(h mirror_highlight sun_fp16 grazing light_on_surface normal_away degenerate)
  vkt_test(10_pbr_fp16_${h} LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
           $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/hard/${h}.json ${VKT_TEST_OUT}/10_fp16_${h} 1e6
           --shading-precision fp16 STDOUT_HAS "finite ok")
endforeach()
vkt_test(10_pbr_precise LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_precise 1e5 --precise
         --shading-precision fp16 STDOUT_HAS "finite ok")
vkt_test(10_pbr_sample_inputs LABEL 10_pbr CMD "${CMAKE_CURRENT_SOURCE_DIR}/pbr/render_finite.sh" ${ch10}
         $<TARGET_FILE:pbr_reference> ${VKT_SCENES}/default.json ${VKT_TEST_OUT}/10_sample_inputs 1e5 --msaa 4
         --sample-inputs STDOUT_HAS "finite ok")
# Each variant does what it says. fp16 shading is used (the image differs from fp32's somewhere)
# and stays close to fp32's: at most 1% of pixels more than 2 steps apart (a regression threshold;
# the numerics harness holds fp16 to its bound value by value, and its median relative error,
# 9e-4, is a fifth of a step in sRGB). Precise marks the shading's arithmetic NoContraction, and
# sample inputs interpolate at each sample: both are read from the SPIR-V the chapter loads.
vkt_test(10_pbr_fp16_default LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 320x180
         --shading-precision fp16 --output ${VKT_TEST_OUT}/10_fp16_default.png STDOUT_HAS "wrote .*10_fp16_default.png")
vkt_test(10_pbr_fp16_close LABEL 10_pbr CMD $<TARGET_FILE:imgcheck> compare ${VKT_TEST_OUT}/10_fp16_default.png
         ${VKT_TEST_OUT}/10_default.png 2 0.01)
vkt_test(10_pbr_fp16_used LABEL 10_pbr CMD $<TARGET_FILE:imgcheck> differ ${VKT_TEST_OUT}/10_fp16_default.png
         ${VKT_TEST_OUT}/10_default.png 0 0.0001)
set_tests_properties(10_pbr_fp16_close 10_pbr_fp16_used PROPERTIES DEPENDS "10_pbr_fp16_default;10_pbr_default")
find_program(VKT_SPIRV_DIS spirv-dis)
if(VKT_SPIRV_DIS)
  foreach(c "precise;NoContraction" "sample;OpDecorate %[A-Za-z0-9_]+ Sample")
    list(GET c 0 variant)
    list(GET c 1 decoration)
    vkt_test(10_pbr_${variant}_spirv LABEL 10_pbr CMD ${VKT_SPIRV_DIS} ${PROJECT_BINARY_DIR}/shaders/pbr_${variant}.frag.spv
             STDOUT_HAS "${decoration}")
  endforeach()
  # GGX's D is `precise` in every shader that shades, fp32 and fp16 alike, so that no compiler may
  # reassociate (a2 / d) / (pi d) into a2 / (pi d d), whose d d underflows in fp16 (as the NVIDIA
  # H200's compiler did): the decoration must reach the SPIR-V the chapter and the harness load.
  foreach(spv pbr.frag pbr_half.frag numerics_half.comp)
    vkt_test(10_pbr_ggx_d_precise_${spv} LABEL 10_pbr CMD ${VKT_SPIRV_DIS} ${PROJECT_BINARY_DIR}/shaders/${spv}.spv
             STDOUT_HAS "OpDecorate %[A-Za-z0-9_]+ NoContraction")
  endforeach()
endif()
# The three strongest at the objects' centre (0, -0.156, 0), by luminance x intensity / distance^2 worked out
# from the scene file: lights 6 (0.881), 7 (0.650) and 0 (0.613), named by their place in the file.
vkt_test(10_pbr_max_lights LABEL 10_pbr CMD ${ch10} --print-plan --scene ${VKT_SCENES}/effects/eight_points.json
         --max-lights 3 STDOUT_HAS "3 point light\\(s\\) \\(lights\\[0\\], lights\\[6\\], lights\\[7\\]\\)")
vkt_test(10_pbr_bad_precision LABEL 10_pbr EXIT 2 CMD ${ch10} --shading-precision fp8
         STDERR_HAS "--shading-precision expects fp32 or fp16, got 'fp8'")
vkt_test(10_pbr_sample_inputs_without_msaa LABEL 10_pbr EXIT 2 CMD ${ch10} --headless --sample-inputs
         STDERR_HAS "--sample-inputs needs --msaa")
vkt_test(10_pbr_bad_max_lights LABEL 10_pbr EXIT 2 CMD ${ch10} --max-lights some STDERR_HAS "--max-lights")
vkt_test(10_pbr_bad_geometry LABEL 10_pbr EXIT 2 CMD ${ch10} --geometry beckmann
         STDERR_HAS "--geometry expects schlick-ggx, smith-ggx or height-correlated, got 'beckmann'")
vkt_test(10_pbr_bad_fresnel LABEL 10_pbr EXIT 2 CMD ${ch10} --fresnel cook STDERR_HAS "--fresnel expects schlick or exact")

# Dynamic rendering (--dynamic-rendering): both passes, with and without MSAA, give the render
# passes' images bit for bit.
vkt_render_test(10_pbr_pass LABEL 10_pbr CMD ${ch10} --size 160x120 --frames 2 --dt 0 --output ${VKT_TEST_OUT}/10_pass.png
                CHECK coverage ${VKT_TEST_OUT}/10_pass.png 0.05)
vkt_dynamic_equals(10_pbr_dynamic 10_pbr 10_pbr_pass 10_pass.png ${ch10} --size 160x120 --frames 2 --dt 0)
vkt_render_test(10_pbr_pass_msaa4 LABEL 10_pbr CMD ${ch10} --size 160x120 --frames 2 --dt 0 --msaa 4
                --output ${VKT_TEST_OUT}/10_pass_msaa4.png CHECK coverage ${VKT_TEST_OUT}/10_pass_msaa4.png 0.05)
vkt_dynamic_equals(10_pbr_dynamic_msaa4 10_pbr 10_pbr_pass_msaa4 10_pass_msaa4.png ${ch10} --size 160x120 --frames 2
                   --dt 0 --msaa 4)

# The environment behind the scene: in a scene of nothing else, every pixel is the environment's
# radiance in its view direction, by a lookup of the equirect image in double, within the bound
# of the GPU's bilinear weights (tests/pbr/ibl_reference.cpp --background-check); and the sun is
# where the camera's rotation puts it. With 4x MSAA too (the triangle covers every sample alike).
foreach(m 1 4)
  vkt_test(10_pbr_background_msaa${m} LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 160x120 --frames 2
           --dt 0 --msaa ${m} --scene ${VKT_TEST_SCENES}/background_only.json --hdr-format rgba32f
           --output-float ${VKT_TEST_OUT}/10_background_${m}.pfm STDOUT_HAS "wrote ")
  set_property(TEST 10_pbr_background_msaa${m} APPEND PROPERTY ENVIRONMENT
               "VKT_THEN=$<TARGET_FILE:ibl_reference>|SEMI|--background-check|SEMI|${VKT_TEST_SCENES}/background_only.json|SEMI|${VKT_TEST_OUT}/10_background_${m}.pfm")
endforeach()
# The plan names it as an effect, and lists it as absent where the scene has no environment;
# --background color leaves it out of a scene that has one.
vkt_test(10_pbr_background_in_plan LABEL 10_pbr CMD ${ch10} --print-plan --scene ${VKT_SCENES}/environment.json
         STDOUT_HAS "environment light \\(environment\\), environment background \\(background\\)")
vkt_test(10_pbr_background_absent LABEL 10_pbr CMD ${ch10} --print-plan --scene ${VKT_SCENES}/environment.json
         --background color STDOUT_HAS "absent, so they cost nothing: .*environment background")
vkt_test(10_pbr_background_flag_needs_environment LABEL 10_pbr EXIT 2 CMD ${ch10} --print-plan --background environment
         STDERR_HAS "--background environment: the scene has no environment")

# Every shading model on scenes without lights and without an environment: what a specialized
# shader still reads is in its pipeline layout. The guide's loop counts the lights from a uniform,
# so it reads the lights' buffer even when the plan has none (it crashed in the validation layer).
foreach(model "--brdf guide" "--brdf guide --uber" "--show D" "--show diffuse" "--show normal" "--geometry smith-ggx"
              "--fresnel exact")
  separate_arguments(flags UNIX_COMMAND "${model}")
  string(REGEX REPLACE "[^A-Za-z0-9]+" "_" tag "${model}")
  string(REGEX REPLACE "^_" "" tag "${tag}")
  vkt_test(10_pbr_no_lights_${tag} LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 32x24
           --scene ${VKT_TEST_SCENES}/plan_no_lights.json ${flags} STDOUT_HAS "frames rendered: 1")
endforeach()
vkt_test(10_pbr_guide_environment_only LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 32x24 --brdf guide
         --scene ${VKT_SCENES}/environment.json --irradiance-samples 64 --prefilter-samples 64 --lut-samples 64
         STDOUT_HAS "frames rendered: 1")
vkt_test(10_pbr_guide_max_lights_0 LABEL 10_pbr CMD ${ch10} --headless --validation strict --size 32x24 --brdf guide
         --max-lights 0 STDOUT_HAS "frames rendered: 1")

# Finite inputs give no magenta pixel: a valid environment of RGBE's exponent 255 (every texel
# 8.5e37) lights a metal sphere. Its mip chain, irradiance and prefiltered map are means that must
# not overflow on the way (a sum of four texels did), and the tone map's exposure must not carry a
# finite texel past float's largest value (times 2 the HDR pass's 3e38 did; times 1e6 the
# background's 8.5e37 does): every pixel saturates to white, in both HDR formats.
foreach(format rgba16f rgba32f)
  foreach(exposure 2 1e6)
    vkt_render_test(10_pbr_max_exponent_${format}_exposure_${exposure} LABEL 10_pbr
                    CMD ${ch10} --size 32x24 --scene ${VKT_TEST_SCENES}/max_exponent_environment.json
                        --hdr-format ${format} --exposure ${exposure} --output ${VKT_TEST_OUT}/10_max_exponent_${format}_${exposure}.png
                    CHECK uniform ${VKT_TEST_OUT}/10_max_exponent_${format}_${exposure}.png 255 255 255)
  endforeach()
endforeach()
vkt_windowed_test(10_pbr_orbit LABEL 10_pbr PROGRAM 10_pbr SIZE 320x240 ARGS --overlay off STEERED orbit.sh "orbit camera ok")
# The overlay (overlay.hpp): headless off is today's image and records nothing of it, on draws it in
# the top-left; in a window it starts shown, O hides and shows it, through resizes.
vkt_windowed_test(10_pbr_overlay LABEL 10_pbr PROGRAM 10_pbr SIZE 960x540 STEERED overlay.sh "overlay ok")
# The knobs (knobs.cpp): +, T, M and Q twice in a window each change the image and print what they
# rebuilt and the plan; the flags they reached render the same images headless. The scene has an
# environment image, so that Q rebuilds its maps.
vkt_windowed_test(10_pbr_knobs LABEL 10_pbr PROGRAM 10_pbr SIZE 320x240 ARGS --scene ${VKT_SCENES}/environment.json
                  STEERED knobs.sh "knobs ok")
vkt_test(10_pbr_bad_overlay LABEL 10_pbr EXIT 2 CMD ${ch10} --headless --overlay yes
         STDERR_HAS "--overlay expects on or off, not \"yes\"")
