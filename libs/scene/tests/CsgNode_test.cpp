// lumo's CSG extension node through the SceneBuilder (NodeTypes.h, SceneBuilder.cpp): the solid
// tree it makes for the ray tracer, and the warnings for what cannot be an operand.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "SceneTextBuild.h"

namespace lumo::scene {
namespace {

using CsgBuild = test::SceneTextBuild;

CsgBuild buildCsg(const std::string& body) {
    return test::buildSceneText("#VRML V2.0 utf8\n" + body, "c.wrl");
}

TEST(CsgNode, NestedOperationsBecomeOneShapeWithASolidTree) {
    const CsgBuild b = buildCsg(
        "Transform { translation 0 1 0 children CSG { operation \"DIFFERENCE\" children [\n"
        "  CSG { children [\n"
        "    Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
        "            geometry Sphere { radius 2 } }\n"
        "    Transform { translation 3 0 0 children Shape { geometry Box { } } } ] }\n"
        "  Shape { appearance Appearance { material Material { diffuseColor 0 0 1 } }\n"
        "          geometry Cylinder { radius 0.5 height 9 } } ] } }\n");
    EXPECT_EQ(b.messages, "");
    ASSERT_EQ(b.scene.shapes.size(), 1u);
    const Shape& shape = b.scene.shapes[0];
    EXPECT_EQ(shape.mesh, -1);  // the rasteriser does not draw CSG
    EXPECT_EQ(shape.worldFromObject[3], glm::vec4(0, 1, 0, 1));
    ASSERT_GE(shape.solid, 0);
    const std::vector<Solid>& solids = b.scene.solids;
    const Solid& root = solids[static_cast<std::size_t>(shape.solid)];
    EXPECT_EQ(root.kind, SolidKind::Difference);
    const Solid& unionSolid = solids[static_cast<std::size_t>(root.operands[0])];
    const Solid& cylinder = solids[static_cast<std::size_t>(root.operands[1])];
    EXPECT_EQ(unionSolid.kind, SolidKind::Union);  // operation's default
    EXPECT_EQ(cylinder.kind, SolidKind::Cylinder);
    EXPECT_EQ(cylinder.height, 9.0f);
    const Solid& sphere = solids[static_cast<std::size_t>(unionSolid.operands[0])];
    const Solid& box = solids[static_cast<std::size_t>(unionSolid.operands[1])];
    EXPECT_EQ(sphere.kind, SolidKind::Sphere);
    EXPECT_EQ(sphere.radius, 2.0f);
    EXPECT_EQ(box.parentFromSolid[3], glm::vec4(3, 0, 0, 1));
    // Every leaf keeps its own material; the box has none (unlit).
    EXPECT_EQ(b.scene.materials[static_cast<std::size_t>(sphere.material)].diffuseColor,
              glm::vec3(1, 0, 0));
    EXPECT_EQ(b.scene.materials[static_cast<std::size_t>(cylinder.material)].diffuseColor,
              glm::vec3(0, 0, 1));
    EXPECT_FALSE(b.scene.materials[static_cast<std::size_t>(box.material)].lit);
}

TEST(CsgNode, WhatCannotBeAnOperandIsAWarningAndNoShape) {
    const CsgBuild b = buildCsg(
        "CSG { children [ Shape { geometry Sphere { } } ] }\n"
        "CSG { operation \"XOR\" children [ Shape { geometry Sphere { } }\n"
        "                                    Shape { geometry Box { } } ] }\n"
        "CSG { children [ Shape { geometry Sphere { } } Group { } ] }\n");
    EXPECT_TRUE(b.scene.shapes.empty());
    EXPECT_TRUE(b.scene.solids.empty());
    EXPECT_EQ(b.messages,
              "c.wrl:2:1: warning: CSG needs exactly 2 children, got 1; CSG skipped\n"
              "c.wrl:3:1: warning: CSG.operation \"XOR\" is not UNION, INTERSECTION or "
              "DIFFERENCE; CSG skipped\n"
              "c.wrl:5:48: warning: Group cannot be a CSG operand (expected a Shape of a Box, "
              "Sphere, Cylinder or Cone, a Transform around one, or a CSG); CSG skipped\n");
}

}  // namespace
}  // namespace lumo::scene
