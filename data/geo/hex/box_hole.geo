// A plate with a through hole: a 1 x 0.6 x 0.4 box minus a cylinder of
// radius 0.15 on its axis (issue 20's example). Meshed all-hex by
// scripts/make_hex_meshes.sh (Gmsh's subdivision of a tet mesh).
SetFactory("OpenCASCADE");
h = DefineNumber[0.08, Name "mesh size"];
Box(1) = {0, 0, 0, 1, 0.6, 0.4};
Cylinder(2) = {0.5, 0.3, 0, 0, 0, 0.4, 0.15};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.CharacteristicLengthMax = h;
