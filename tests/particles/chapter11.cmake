# Chapter 11: the physics against double-precision and closed-form references, energy along an
# orbit, large and awkward time steps, occlusion in the image, particle counts and bad input.
set(ch11 $<TARGET_FILE:11_compute_particles>)
add_executable(particle_reference particles/reference.cpp)
target_link_libraries(particle_reference PRIVATE vkt::particles vkt_warnings)
set(VKT_PARTICLES "${CMAKE_CURRENT_SOURCE_DIR}/data/particles")
set(ref $<TARGET_FILE:particle_reference>)
set(run11 ${ch11} --headless --validation strict --size 64x48)

# After K = 100 steps (50 frames of 2), each integrator's GPU state equals the double reference
# of the same integrator: gravity, drag, a softened attractor and the ground, with respawns.
foreach(i euler semi-implicit verlet rk4)
  vkt_test(11_particles_integrate_${i} LABEL 11_compute_particles CMD ${run11} --frames 50 --dt 0.02
           --scene ${VKT_PARTICLES}/everything.json --integrator ${i} --dump-particles ${VKT_TEST_OUT}/11_int_${i}.json
           STDOUT_HAS "frames rendered: 50")
  set_property(TEST 11_particles_integrate_${i} APPEND PROPERTY ENVIRONMENT
               "VKT_THEN=${ref}|SEMI|integrate|SEMI|${VKT_PARTICLES}/everything.json|SEMI|${VKT_TEST_OUT}/11_int_${i}.json|SEMI|--tolerance|SEMI|1e-4")
endforeach()
set_tests_properties(11_particles_integrate_semi-implicit PROPERTIES FIXTURES_SETUP particles_everything)
# Births and deaths counted in whole steps: the same scene with every life one float ULP longer
# (everything_ulp.json) gives the same births, deaths and lives. On float time, particle 64 of
# this scene is born a step later when its wait is an ULP longer, as it was on an NVIDIA H200.
vkt_test(11_particles_same_events LABEL 11_compute_particles CMD ${run11} --frames 50 --dt 0.02
         --scene ${VKT_PARTICLES}/everything_ulp.json --integrator semi-implicit
         --dump-particles ${VKT_TEST_OUT}/11_int_ulp.json STDOUT_HAS "frames rendered: 50")
set_property(TEST 11_particles_same_events APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|same-events|SEMI|${VKT_TEST_OUT}/11_int_semi-implicit.json|SEMI|${VKT_TEST_OUT}/11_int_ulp.json")
set_tests_properties(11_particles_same_events PROPERTIES FIXTURES_REQUIRED particles_everything)
# The exact update on gravity with drag: the double reference, and the closed form to rounding.
vkt_test(11_particles_integrate_exact LABEL 11_compute_particles CMD ${run11} --frames 100 --dt 0.01
         --scene ${VKT_PARTICLES}/drag.json --dump-particles ${VKT_TEST_OUT}/11_int_exact.json STDOUT_HAS "frames rendered: 100")
set_property(TEST 11_particles_integrate_exact APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|integrate|SEMI|${VKT_PARTICLES}/drag.json|SEMI|${VKT_TEST_OUT}/11_int_exact.json|SEMI|--tolerance|SEMI|1e-5")
foreach(s projectile drag)
  vkt_test(11_particles_closed_form_${s} LABEL 11_compute_particles CMD ${run11} --frames 100 --dt 0.01
           --scene ${VKT_PARTICLES}/${s}.json --dump-particles ${VKT_TEST_OUT}/11_closed_${s}.json STDOUT_HAS "frames rendered: 100")
  set_property(TEST 11_particles_closed_form_${s} APPEND PROPERTY ENVIRONMENT
               "VKT_THEN=${ref}|SEMI|closed-form|SEMI|${VKT_PARTICLES}/${s}.json|SEMI|${VKT_TEST_OUT}/11_closed_${s}.json|SEMI|--expect-max|SEMI|2e-5")
endforeach()
# The order of convergence of every integrator, against the true motion (Dormand-Prince 5(4) in
# double, tests/particles/dormand_prince.hpp): runs at h, h/2 and h/4 along half an orbit of a point
# mass, the least-squares slope of log error against log h within 0.3 of the theoretical order. With
# linear drag, which every integrator applies as an exact decay split in halves around its step
# (Strang splitting, second order), RK4 falls to order 2; the others keep theirs. Euler's methods
# reach their asymptotic order only at small steps: 256 to 1024 steps per half orbit, against 8 to
# 32 for Verlet and RK4 (whose errors at 32 steps, 1e-5 m, still lie far above float's rounding).
foreach(c "euler;1;1" "semi-implicit;1;1" "verlet;2;2" "rk4;4;2")
  list(GET c 0 i)
  list(GET c 1 order)
  list(GET c 2 order_with_drag)
  foreach(sc orbit_order orbit_drag_order)
    if(sc STREQUAL "orbit_order")
      set(expect ${order})
    else()
      set(expect ${order_with_drag})
    endif()
    if(i STREQUAL "euler" OR i STREQUAL "semi-implicit")
      set(runs "64;128;256")
      set(frames --frames 4 --dt 0.7853981634)
    else()
      set(runs "8;16;32")
      set(frames --frames 1 --dt 3.14159265)
    endif()
    set(dumps "")
    foreach(n ${runs})
      set(name 11_particles_order_${sc}_${i}_${n})
      vkt_test(${name} LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 16x16 ${frames}
               --substeps ${n} --integrator ${i} --scene ${VKT_PARTICLES}/${sc}.json --dump-particles ${VKT_TEST_OUT}/${name}.json)
      list(APPEND dumps ${VKT_TEST_OUT}/${name}.json)
    endforeach()
    vkt_test(11_particles_order_${sc}_${i} LABEL 11_compute_particles CMD ${ref} order ${VKT_PARTICLES}/${sc}.json ${dumps} --order ${expect}
             STDOUT_HAS "measured order" "order ok")
    list(TRANSFORM runs PREPEND 11_particles_order_${sc}_${i}_)
    set_tests_properties(11_particles_order_${sc}_${i} PROPERTIES DEPENDS "${runs}")
  endforeach()
endforeach()
# Energy and angular momentum along two Kepler orbits of a point mass (circular, and eccentricity
# 0.21) over 9820 steps of 2.5 ms (500 frames of 20 substeps, about four turns). The energy of
# semi-implicit Euler, velocity Verlet and RK4 stays within 1e-3 with no trend (a regression
# threshold: they measure 5e-4, 5e-5 and 9e-6 on lavapipe, bench/results/2026-12-24-lavapipe-kepler);
# explicit Euler gains energy steadily (10%). The
# angular momentum is conserved by the force, exactly by semi-implicit Euler and Verlet, and by RK4
# to within its truncation error ((h w)^4 ~ 4e-11 a step): what remains is rounding, at most 8 ULP
# of float a step (4 roundings of x and v), 9820 x 8 x 2^-24 = 4.7e-3 in all. Explicit Euler
# conserves neither and is held only to its growth.
foreach(c "semi-implicit;--max-drift;1e-3;--max-momentum-drift;4.7e-3" "verlet;--max-drift;1e-3;--max-momentum-drift;4.7e-3"
          "rk4;--max-drift;1e-3;--max-momentum-drift;4.7e-3" "euler;--min-growth;0.05")
  list(GET c 0 i)
  list(GET c 1 flag)
  list(GET c 2 value)
  set(momentum "")
  list(LENGTH c n)
  if(n GREATER 3)
    list(GET c 3 mflag)
    list(GET c 4 mvalue)
    set(momentum "|SEMI|${mflag}|SEMI|${mvalue}")
  endif()
  vkt_test(11_particles_energy_${i} LABEL 11_compute_particles CMD ${run11} --size 16x16 --frames 500 --dt 0.05
           --substeps 20 --integrator ${i} --scene ${VKT_PARTICLES}/orbit.json --dump-particles ${VKT_TEST_OUT}/11_energy_${i}.json
           --dump-every 10 STDOUT_HAS "frames rendered: 500")
  set_property(TEST 11_particles_energy_${i} APPEND PROPERTY ENVIRONMENT
               "VKT_THEN=${ref}|SEMI|energy|SEMI|${VKT_PARTICLES}/orbit.json|SEMI|${VKT_TEST_OUT}/11_energy_${i}.json|SEMI|${flag}|SEMI|${value}${momentum}")
endforeach()
# Long steps: dt = 0.5 s and a 10 s frame are split into steps of at most max_step; the step
# counter started at 10^6 frames' worth, and just before it wraps at 2^32: the state stays finite.
foreach(c "dt_half;--dt;0.5" "hitch;--dt;10" "late;--start-tick;6000000" "wrap;--start-tick;4294967290"
          "nonfinite;--scene;${VKT_PARTICLES}/nonfinite.json")
  list(GET c 0 name)
  list(REMOVE_AT c 0)
  vkt_test(11_particles_finite_${name} LABEL 11_compute_particles CMD ${run11} --frames 6
           --particles 4096 ${c} --dump-particles ${VKT_TEST_OUT}/11_finite_${name}.json STDOUT_HAS "frames rendered: 6")
  set_property(TEST 11_particles_finite_${name} APPEND PROPERTY ENVIRONMENT
               "VKT_THEN=${ref}|SEMI|finite|SEMI|${VKT_TEST_OUT}/11_finite_${name}.json")
endforeach()
# AoS and SoA are the same simulation: bit-identical state.
foreach(l aos soa)
  vkt_test(11_particles_layout_${l} LABEL 11_compute_particles CMD ${run11} --frames 20 --dt 0.02 --layout ${l}
           --scene ${VKT_PARTICLES}/everything.json --dump-particles ${VKT_TEST_OUT}/11_layout_${l}.json)
endforeach()
vkt_test(11_particles_layouts_equal LABEL 11_compute_particles CMD ${CMAKE_COMMAND} -E compare_files
         ${VKT_TEST_OUT}/11_layout_aos.json ${VKT_TEST_OUT}/11_layout_soa.json)
set_tests_properties(11_particles_layouts_equal PROPERTIES DEPENDS "11_particles_layout_aos;11_particles_layout_soa")
# The update on the compute queue (its own submission, two semaphores, and ownership transfers
# where that queue is of another family: a dedicated compute family on most GPUs, the graphics
# family on lavapipe) is the same simulation: bit-identical state and
# snapshots, and every integrator's check passes there too.
foreach(q graphics compute)
  vkt_test(11_particles_queue_${q} LABEL 11_compute_particles CMD ${run11} --frames 20 --dt 0.02 --update-queue ${q}
           --scene ${VKT_PARTICLES}/everything.json --dump-every 5 --dump-particles ${VKT_TEST_OUT}/11_queue_${q}.json
           --compare-bandwidth --timings ${VKT_TEST_OUT}/11_queue_${q}_timings.json
           STDOUT_HAS "particle update: on the (${q} queue|dedicated ${q} family)" "frames rendered: 20")
endforeach()
vkt_test(11_particles_queues_equal LABEL 11_compute_particles CMD ${CMAKE_COMMAND} -E compare_files
         ${VKT_TEST_OUT}/11_queue_graphics.json ${VKT_TEST_OUT}/11_queue_compute.json)
set_tests_properties(11_particles_queues_equal PROPERTIES DEPENDS "11_particles_queue_graphics;11_particles_queue_compute")
# Its timings: the three passes timed on the compute queue reach the timings file.
set_property(TEST 11_particles_queue_compute APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${CMAKE_COMMAND}|SEMI|-DFILE=${VKT_TEST_OUT}/11_queue_compute_timings.json|SEMI|-DPASSES=particle update,buffer copy,compute copy|SEMI|-P|SEMI|${CMAKE_CURRENT_SOURCE_DIR}/check_timings.cmake")
vkt_test(11_particles_queue_compute_integrate LABEL 11_compute_particles CMD ${run11} --frames 50 --dt 0.02
         --update-queue compute --integrator verlet --scene ${VKT_PARTICLES}/everything.json
         --dump-particles ${VKT_TEST_OUT}/11_queue_int.json STDOUT_HAS "frames rendered: 50")
set_property(TEST 11_particles_queue_compute_integrate APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|integrate|SEMI|${VKT_PARTICLES}/everything.json|SEMI|${VKT_TEST_OUT}/11_queue_int.json|SEMI|--tolerance|SEMI|1e-4")
vkt_test(11_particles_queue_compute_occlusion LABEL 11_compute_particles CMD ${ch11} --headless --validation strict
         --size 128x128 --frames 4 --dt 0.05 --update-queue compute --scene ${VKT_PARTICLES}/occlusion.json
         --output-float ${VKT_TEST_OUT}/11_queue_occlusion.pfm --hdr-format rgba32f --tonemap none)
set_property(TEST 11_particles_queue_compute_occlusion APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|occlusion|SEMI|${VKT_PARTICLES}/occlusion.json|SEMI|${VKT_TEST_OUT}/11_queue_occlusion.pfm")
vkt_test(11_particles_bad_queue LABEL 11_compute_particles EXIT 2 CMD ${ch11} --update-queue async
         STDERR_HAS "--update-queue expects graphics or compute, got 'async'")
# A particle in front of the sphere shows, one behind it is hidden, one beside it shows.
vkt_test(11_particles_occlusion LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 128x128
         --frames 4 --dt 0.05 --scene ${VKT_PARTICLES}/occlusion.json --output-float ${VKT_TEST_OUT}/11_occlusion.pfm
         --hdr-format rgba32f --tonemap none)
set_property(TEST 11_particles_occlusion APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|occlusion|SEMI|${VKT_PARTICLES}/occlusion.json|SEMI|${VKT_TEST_OUT}/11_occlusion.pfm")
vkt_test(11_particles_occlusion_msaa LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 128x128
         --frames 4 --dt 0.05 --scene ${VKT_PARTICLES}/occlusion.json --output-float ${VKT_TEST_OUT}/11_occlusion4.pfm
         --hdr-format rgba32f --msaa 4)
set_property(TEST 11_particles_occlusion_msaa APPEND PROPERTY ENVIRONMENT
             "VKT_THEN=${ref}|SEMI|occlusion|SEMI|${VKT_PARTICLES}/occlusion.json|SEMI|${VKT_TEST_OUT}/11_occlusion4.pfm")
# Counts: none, one, not a multiple of the workgroup, 2^20; the default scene; points.
foreach(n 0 1 257 1048576)
  vkt_test(11_particles_count_${n} LABEL 11_compute_particles CMD ${run11} --frames 3 --dt 0.02 --particles ${n}
           --workgroup 64 --timings ${VKT_TEST_OUT}/11_count_${n}.json STDOUT_HAS "particles: ${n} from" "frames rendered: 3")
endforeach()
vkt_test(11_particles_default LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 320x180
         --frames 30 --dt 0.033 --output ${VKT_TEST_OUT}/11_default.png --output-float ${VKT_TEST_OUT}/11_default.pfm
         STDOUT_HAS "particles: 65536 from 2 emitter" "wrote .*11_default.pfm")
vkt_test(11_particles_default_finite LABEL 11_compute_particles CMD $<TARGET_FILE:pbr_reference> --finite
         ${VKT_TEST_OUT}/11_default.pfm 1e4 STDOUT_HAS "finite ok")
set_tests_properties(11_particles_default_finite PROPERTIES DEPENDS 11_particles_default)
vkt_test(11_particles_points LABEL 11_compute_particles CMD ${run11} --frames 10 --dt 0.03
         --scene ${VKT_PARTICLES}/points.json STDOUT_HAS "drawn as points")
vkt_test(11_particles_compare_bandwidth LABEL 11_compute_particles CMD ${run11} --frames 3 --particles 65536
         --compare-bandwidth --timings ${VKT_TEST_OUT}/11_bandwidth.json STDOUT_HAS "wrote .*11_bandwidth.json")
vkt_test(11_particles_print_plan LABEL 11_compute_particles CMD ${ch11} --print-plan --scene ${VKT_PARTICLES}/everything.json
         STDOUT_HAS "gravity: compiled in" "attractor: compiled in" "ground: compiled in")
vkt_test(11_particles_print_plan_absent LABEL 11_compute_particles CMD ${ch11} --print-plan --scene ${VKT_PARTICLES}/projectile.json
         STDOUT_HAS "gravity: compiled in" "drag: left out" "attractor: left out" "ground: left out")
# --quality: a better integrator and shorter steps as the preset rises; an exact integrator stays.
vkt_test(11_particles_quality_high LABEL 11_compute_particles CMD ${ch11} --print-plan --quality high
         --scene ${VKT_PARTICLES}/everything.json STDOUT_HAS "integrator verlet, 2 substep\\(s\\) per frame at least, steps of at most 0.008333 s")
vkt_test(11_particles_quality_low LABEL 11_compute_particles CMD ${ch11} --print-plan --quality low
         --scene ${VKT_PARTICLES}/everything.json STDOUT_HAS "integrator semi-implicit, 2 substep\\(s\\) per frame at least, steps of at most 0.03333 s")
vkt_test(11_particles_quality_exact_kept LABEL 11_compute_particles CMD ${ch11} --print-plan --quality reference
         --scene ${VKT_PARTICLES}/projectile.json STDOUT_HAS "integrator exact")
vkt_test(11_particles_quality_flag_wins LABEL 11_compute_particles CMD ${ch11} --print-plan --quality reference
         --integrator euler --scene ${VKT_PARTICLES}/everything.json STDOUT_HAS "integrator euler")
vkt_windowed_test(11_particles_windowed LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x180
                  ARGS --particles 4096 --overlay off)
vkt_windowed_test(11_particles_windowed_compute_queue LABEL 11_compute_particles PROGRAM 11_compute_particles
                  SIZE 320x180 ARGS --particles 4096 --update-queue compute --overlay off)
# Dynamic rendering: the particles drawn inside chapter 10's HDR pass the same, bit for bit.
vkt_render_test(11_particles_pass LABEL 11_compute_particles CMD ${ch11} --size 160x90 --frames 4 --dt 0.05
                --particles 4096 --output ${VKT_TEST_OUT}/11_pass.png CHECK coverage ${VKT_TEST_OUT}/11_pass.png 0.05)
vkt_dynamic_equals(11_particles_dynamic 11_compute_particles 11_particles_pass 11_pass.png ${ch11} --size 160x90
                   --frames 4 --dt 0.05 --particles 4096)
vkt_windowed_test(11_particles_windowed_dynamic LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x180
                  ARGS --particles 4096 --dynamic-rendering --overlay off)

# Bad input: one line naming the file and the field, or the flag; nothing written.
foreach(c IN ITEMS "bad_integrator;particles.integrator: unknown integrator \"leapfrog\""
               "bad_exact_attractor;particles.integrator: \"exact\" has a closed form for constant gravity and drag only"
               "bad_life;particles.emitters\\[0\\].life: the longest life is shorter than the shortest"
               "bad_no_emitter;particles: particles need at least one emitter"
               "bad_restitution;particles.forces.ground.restitution: must be in \\[0, 1\\], got 1.5")
  list(GET c 0 name)
  list(GET c 1 message)
  vkt_test(11_particles_${name} LABEL 11_compute_particles EXIT 1 CMD ${run11} --scene ${VKT_PARTICLES}/${name}.json
           --output ${VKT_TEST_OUT}/11_${name}.png STDERR_HAS "^11_compute_particles: error: scene .*${name}.json: ${message}"
           STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/11_${name}.png)
endforeach()
vkt_test(11_particles_too_many LABEL 11_compute_particles EXIT 1 CMD ${run11} --particles 268435456
         --output ${VKT_TEST_OUT}/11_too_many.png
         STDERR_HAS "--particles 268435456: the particles need 12288.0 MiB, 4096.0 MiB per member array" STDERR_LINES_MAX 1 ABSENT ${VKT_TEST_OUT}/11_too_many.png)
vkt_test(11_particles_bad_workgroup LABEL 11_compute_particles EXIT 2 CMD ${run11} --particles 16 --workgroup 100000
         STDERR_HAS "--workgroup 100000: .* allows 1 to [0-9]+ invocations")
vkt_test(11_particles_bad_layout LABEL 11_compute_particles EXIT 2 CMD ${ch11} --layout soaa STDERR_HAS "--layout expects soa or aos")
vkt_test(11_particles_bad_integrator_flag LABEL 11_compute_particles EXIT 2 CMD ${ch11} --integrator leapfrog
         STDERR_HAS "unknown integrator \"leapfrog\"")
vkt_test(11_particles_exact_with_attractor LABEL 11_compute_particles EXIT 2 CMD ${ch11}
         --scene ${VKT_PARTICLES}/everything.json --integrator exact STDERR_HAS "--integrator exact: the scene has an attractor")
vkt_test(11_particles_dump_every_alone LABEL 11_compute_particles EXIT 2 CMD ${ch11} --dump-every 5
         STDERR_HAS "--dump-every needs --dump-particles")

# Under the sanitizers too (scripts/test.sh, the asan-smoke preset): the particle parser, the
# update and draw pipelines, the dump.
set_property(TEST 11_particles_integrate_semi-implicit 11_particles_bad_integrator 11_particles_bad_life
                  11_particles_print_plan 11_particles_count_257 11_particles_finite_nonfinite APPEND PROPERTY LABELS asan)

# The guide's shading on a scene without lights: its loop reads the lights' buffer whatever the
# plan, so the frame set's layout has it (the validation layer crashed on the missing binding).
vkt_test(11_particles_guide_no_lights LABEL 11_compute_particles CMD ${run11} --frames 2 --dt 0.02 --brdf guide
         --scene ${VKT_TEST_SCENES}/plan_no_lights.json STDOUT_HAS "frames rendered: 2")

# SIGINT while the window is resized over and over: no swapchain recreation starts and no frame
# begins after it, as the run's last line counts them (it used to recreate and render once more).
vkt_test(11_particles_signal_during_resizes LABEL "11_compute_particles;windowed" WINDOWED
         CMD "${CMAKE_CURRENT_SOURCE_DIR}/resize_signal.sh" ${ch11} 800x600 ${VKT_TEST_OUT}/11_resize_signal.json
         STDOUT_HAS "resize signal run ok")
set_tests_properties(11_particles_signal_during_resizes PROPERTIES RUN_SERIAL TRUE)
vkt_class("signals and pipes" 11_particles_signal_during_resizes)
# The orbit camera steers the renderer chapter 11 draws with: the scene and its particles move together.
vkt_windowed_test(11_particles_orbit LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x240
                  ARGS --overlay off STEERED orbit.sh "orbit camera ok")
# The integrator knob (knobs.cpp): I in a window prints the rebuilt update and the plan with the
# next integrator, twice, under strict validation.
vkt_windowed_test(11_particles_knobs LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x180
                  ARGS --particles 4096 --overlay off STEERED particle_knobs.sh "particle knobs ok")
# The substeps knob (knobs.cpp): S three times in a window; the particles it leaves have their lives
# in the last step, and are where the closed form puts them after the frames' time. Both layouts,
# the second with the update on the compute queue (the knob's copies on its family).
vkt_windowed_test(11_particles_substeps_knob LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x180
                  ARGS ${VKT_PARTICLES}/substeps_knob.json STEERED particle_substeps.sh "particle substeps ok")
vkt_windowed_test(11_particles_substeps_knob_aos LABEL 11_compute_particles PROGRAM 11_compute_particles SIZE 320x180
                  ARGS ${VKT_PARTICLES}/substeps_knob.json --layout aos --update-queue compute
                  STEERED particle_substeps.sh "particle substeps ok")
# Chapter 10's overlay over the particles, headless, with the compute queue's passes timed in it.
vkt_test(11_particles_overlay LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 320x180
         --particles 4096 --update-queue compute --frames 4 --overlay on --output ${VKT_TEST_OUT}/11_overlay.png
         STDOUT_HAS "wrote .*11_overlay.png")
vkt_test(11_particles_overlay_off LABEL 11_compute_particles CMD ${ch11} --headless --validation strict --size 320x180
         --particles 4096 --update-queue compute --frames 4 --overlay off --output ${VKT_TEST_OUT}/11_overlay_off.png
         STDOUT_HAS "wrote .*11_overlay_off.png")
# The panel is drawn: a twentieth of the image at least differs from the run without it.
vkt_test(11_particles_overlay_drawn LABEL 11_compute_particles CMD $<TARGET_FILE:imgcheck> differ
         ${VKT_TEST_OUT}/11_overlay.png ${VKT_TEST_OUT}/11_overlay_off.png 8 0.05)
set_tests_properties(11_particles_overlay_drawn PROPERTIES DEPENDS "11_particles_overlay;11_particles_overlay_off")
