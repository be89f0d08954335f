// The study's plate, 400 mm x 400 mm x 5 mm, centred on the origin, top face at z = +h/2,
// for the Gmsh reader tests: gmsh -3 -order 2 -format msh41 plate.geo -o plate.msh
// Mesh size: override with -setnumber size VALUE (m).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.04 ];
Box(1) = {-0.2, -0.2, -0.0025, 0.4, 0.4, 0.005};
// Surfaces of an OpenCASCADE box: 1, 2 (x = min, max), 3, 4 (y = min, max), 5, 6 (z = min, max).
Physical Surface("clamped") = {1, 2, 3, 4};
Physical Volume("plate") = {1};
Mesh.MeshSizeMax = size;
Mesh.SecondOrderLinear = 1;
