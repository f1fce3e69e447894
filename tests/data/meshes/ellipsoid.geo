// A liver-sized ellipsoid (semi-axes 100 x 65 x 40 mm, in metres) filled with
// 4-node tetrahedra. Made into the .msh test files by scripts/make-test-meshes.sh.
//   h        target edge length, m (-setnumber h 0.015)
//   capsule  1 = also save the boundary triangles as Physical Surface "capsule"
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.015, Name "h"}, capsule = {1, Name "capsule"} ];
Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.10, 0.065, 0.04}} { Volume{1}; }
Physical Volume("liver", 1) = {1};
If (capsule)
  Physical Surface("capsule", 2) = {1};
EndIf
Mesh.CharacteristicLengthMax = h;
