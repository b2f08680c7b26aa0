# Chapter 10's fragment shader with every combination of the variants that change types or
# qualifiers (renderer.cpp's pbrFragmentFile names them): fp16 shading, precise, sample inputs.
set(pbr_variants "")
foreach(half "" "_half")
  foreach(precise "" "_precise")
    foreach(samples "" "_sample")
      set(name "${half}${precise}${samples}")
      if(name STREQUAL "")
        continue()
      endif()
      set(macros "")
      if(half)
        list(APPEND macros PBR_HALF)
      endif()
      if(precise)
        list(APPEND macros PBR_PRECISE)
      endif()
      if(samples)
        list(APPEND macros PBR_SAMPLE_INPUTS)
      endif()
      string(REPLACE ";" "," macros "${macros}")
      list(APPEND pbr_variants "pbr${name}.frag=pbr.frag:${macros}")
    endforeach()
  endforeach()
endforeach()
vkt_add_shaders(spirv SOURCES pattern.comp triangle.vert triangle.frag mesh.vert mesh.frag textured.frag model.vert model.frag depth_pair.vert flat_colour.frag bandwidth.comp numerics.comp pbr.vert pbr.frag fullscreen.vert tonemap.frag background.vert background.frag ibl.comp particles.comp particle.vert particle.frag
                 VARIANTS numerics_half.comp=numerics.comp:BRDF_HALF
                          numerics_half_float_floors.comp=numerics.comp:BRDF_HALF_WITH_FLOAT_FLOORS
                          ${pbr_variants})
