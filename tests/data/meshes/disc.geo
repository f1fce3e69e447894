// A flat disc of radius 50 mm in the plane z = 0, meshed with 3-node
// triangles. No physical groups, so Gmsh also saves its corner point (type 15)
// and boundary line segments (type 1), which the reader must skip.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.008, Name "h"} ];
Disk(1) = {0, 0, 0, 0.05, 0.05};
Mesh.CharacteristicLengthMax = h;
