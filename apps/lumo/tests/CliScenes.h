// Scenes the rendering CLI tests (trace, render) share.
#pragma once

namespace lumo::test {

// A white sphere (radius 2) in front of the default Viewpoint, lit head-on by a DirectionalLight
// along -Z (the headlight off), on a uniform background 0.25 0.5 1.
inline constexpr const char* kLitSphereScene =
    "#VRML V2.0 utf8\n"
    "NavigationInfo { headlight FALSE }\n"
    "Background { skyColor 0.25 0.5 1 }\n"
    "DirectionalLight { direction 0 0 -1 }\n"
    "Shape {\n"
    "  appearance Appearance {\n"
    "    material Material { diffuseColor 1 1 1\n"
    "                        ambientIntensity 0 }\n"
    "  }\n"
    "  geometry Sphere { radius 2 }\n"
    "}\n";

// lumo's CSG node: the sphere with a unit box cut out where it faces the camera (the box spans
// z 1.5 .. 2.5, so the centre ray meets the cavity's floor at z = 1.5, 8.5 from the camera).
inline constexpr const char* kCsgSphereScene =
    "#VRML V2.0 utf8\n"
    "NavigationInfo { headlight FALSE }\n"
    "DirectionalLight { direction 0 0 -1 }\n"
    "CSG { operation \"DIFFERENCE\" children [\n"
    "  Shape { appearance Appearance { material Material { } } geometry Sphere { radius 2 } }\n"
    "  Transform { translation 0 0 2 children Shape { geometry Box { size 1 1 1 } } } ] }\n";

// The same sphere riding a PositionInterpolator across the view over a 10 s loop: far to the
// left at t = 0 (the centre pixel shows the sky), on the axis at t = 5 s.
inline constexpr const char* kMovingSphereScene =
    "#VRML V2.0 utf8\n"
    "NavigationInfo { headlight FALSE }\n"
    "Background { skyColor 0.25 0.5 1 }\n"
    "DirectionalLight { direction 0 0 -1 }\n"
    "DEF Clock TimeSensor { cycleInterval 10 loop TRUE }\n"
    "DEF Path PositionInterpolator { key [0 1] keyValue [-100 0 0, 100 0 0] }\n"
    "DEF Mover Transform { children Shape {\n"
    "  appearance Appearance { material Material { diffuseColor 1 1 1 ambientIntensity 0 } }\n"
    "  geometry Sphere { radius 2 } } }\n"
    "ROUTE Clock.fraction_changed TO Path.set_fraction\n"
    "ROUTE Path.value_changed TO Mover.set_translation\n";

}  // namespace lumo::test
