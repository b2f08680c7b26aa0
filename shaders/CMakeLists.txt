vkt_add_shaders(spirv SOURCES pattern.comp triangle.vert triangle.frag mesh.vert mesh.frag textured.frag model.vert model.frag depth_pair.vert flat_colour.frag bandwidth.comp numerics.comp)
