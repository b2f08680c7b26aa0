// OBJ loading on small files written by the test: deduplication, computed normals, polygons,
// materials and groups, and each kind of bad file.
#include "error.hpp"
#include "model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

std::string write(const std::string& name, const std::string& text) {
    const std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

std::string errorOf(const std::string& path) {
    try {
        vkt::loadObj(path);
    } catch (const vkt::Error& e) {
        return e.what();
    }
    return "";
}

TEST(Obj, QuadWithoutNormalsGetsTheFaceNormalAndIsTriangulated) {
    const auto mesh = vkt::loadObj(
        write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n"));
    EXPECT_TRUE(mesh.normalsComputed);
    EXPECT_EQ(mesh.indices.size(), 6u);  // one quad, two triangles
    EXPECT_EQ(mesh.vertices.size(), 4u); // the shared diagonal corners are stored once
    for (const auto& v : mesh.vertices) {
        EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f); // counter-clockwise seen from +z
        EXPECT_NEAR(v.normal.x, 0.0f, 1e-6f);
    }
    // v is flipped: OBJ's v = 0 is the bottom row of the image.
    EXPECT_FLOAT_EQ(mesh.vertices[0].uv.y, 1.0f);
    EXPECT_EQ(mesh.boundsMax, glm::vec3(1, 1, 0));
}

TEST(Obj, CornersWithDifferentNormalsStaySeparate) {
    // Two triangles share an edge but not normals: 6 distinct corners... except equal ones.
    const auto mesh = vkt::loadObj(write("hinge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn 0 1 0\n"
                                                      "f 1//1 2//1 3//1\nf 1//2 4//2 2//2\n"));
    EXPECT_FALSE(mesh.normalsComputed);
    EXPECT_EQ(mesh.vertices.size(), 6u);
    EXPECT_EQ(mesh.faceCorners, 6u);
}

TEST(Obj, SmoothNormalsAreAreaWeighted) {
    // A tent of four equal triangles, two per slope. Ridge corner (1,1,1) touches two left-slope
    // triangles (normal (-1,1,0)/sqrt2) and one right-slope one ((1,1,0)/sqrt2): its normal is
    // the area-weighted sum 2(-1,1,0) + (1,1,0) = (-1,3,0), normalized; (1,1,0) the mirror image.
    const auto mesh = vkt::loadObj(write("tent.obj", "v 0 0 0\nv 0 0 1\nv 1 1 0\nv 1 1 1\nv 2 0 0\nv 2 0 1\n"
                                                     "f 1 2 4\nf 1 4 3\nf 3 4 6\nf 3 6 5\n"));
    ASSERT_TRUE(mesh.normalsComputed);
    const double s = 1.0 / std::sqrt(10.0);
    int ridge = 0;
    for (const auto& v : mesh.vertices)
        if (v.position.x == 1.0f) {
            ++ridge;
            EXPECT_NEAR(v.normal.x, v.position.z == 1.0f ? -s : s, 1e-6);
            EXPECT_NEAR(v.normal.y, 3 * s, 1e-6);
            EXPECT_NEAR(v.normal.z, 0.0, 1e-6);
        }
    EXPECT_EQ(ridge, 2);
}

TEST(Obj, MaterialsAndGroups) {
    write("two.mtl", "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\nmap_Kd green.png\n");
    const auto mesh =
        vkt::loadObj(write("two.obj", "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                      "g a\nusemtl red\nf 1 2 3\ng b\nusemtl green\nf 2 4 3\nusemtl red\nf 1 3 2\n"));
    EXPECT_EQ(mesh.groups, 2u);
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_EQ(mesh.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(std::filesystem::path(mesh.materials[1].diffuseTexture).filename(), "green.png");
    ASSERT_EQ(mesh.submeshes.size(), 2u); // red's two triangles are drawn together
    EXPECT_EQ(mesh.submeshes[0].material, 0);
    EXPECT_EQ(mesh.submeshes[0].indexCount, 6u);
    EXPECT_EQ(mesh.submeshes[1].material, 1);
    EXPECT_EQ(mesh.submeshes[1].firstIndex, 6u);
}

TEST(Obj, BadFilesAreClearErrors) {
    EXPECT_NE(errorOf(testing::TempDir() + "/nope.obj").find("nope.obj: no such file"), std::string::npos);
    EXPECT_NE(errorOf(write("empty.obj", "")).find("empty.obj: the file is empty"), std::string::npos);
    EXPECT_NE(errorOf(write("points.obj", "v 0 0 0\nv 1 0 0\n")).find("points.obj: it has no faces"),
              std::string::npos);
    EXPECT_NE(errorOf(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"))
                  .find("refers to vertex 9, but the file has 3"),
              std::string::npos);
    EXPECT_NE(errorOf(write("nrange.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//5\n"))
                  .find("refers to normal 5 of 1"),
              std::string::npos);
}

} // namespace
