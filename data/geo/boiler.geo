// Boiler-like stand-in for the paper's t-fired boiler (Table 13): a tall
// furnace box whose upper part holds two banks of horizontal tubes that run
// from wall to wall, plus a hopper-like sloped floor. Units: metres.
// Meshed by scripts/make_geo_meshes.sh with Gmsh's optimizers off, so the
// tets are Delaunay output with the slivers that entails.
SetFactory("OpenCASCADE");

W = 4.0;  D = 2.0;  H = 6.0;  // furnace width (x), depth (y), height (z)
r = 0.09;                      // tube radius
h = DefineNumber[0.32, Name "mesh size"];

Box(1) = {0, 0, 0, W, D, H};
// Hopper: cut the two lower corners with wedges (slope 1 m over 1.2 m).
// A wedge slopes in its xy-plane; turn it so that it slopes in xz and
// spans the depth, then mirror it for the other corner.
Wedge(2) = {0, 0, 0, 1.2, 1.0, D, 0};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi / 2} { Volume{2}; }
Translate {0, D, 0} { Volume{2}; }
Wedge(3) = {0, 0, 0, 1.2, 1.0, D, 0};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi / 2} { Volume{3}; }
Translate {0, D, 0} { Volume{3}; }
Symmetry {1, 0, 0, -W / 2} { Volume{3}; }

// Bank 1: 6 tubes along y at z = 4.2, bank 2: 5 staggered tubes at z = 4.8.
t = 10;
For i In {0:5}
  Cylinder(t) = {0.55 + 0.58 * i, -0.1, 4.2, 0, D + 0.2, 0, r};
  t += 1;
EndFor
For i In {0:4}
  Cylinder(t) = {0.84 + 0.58 * i, -0.1, 4.8, 0, D + 0.2, 0, r};
  t += 1;
EndFor
// A superheater bank hanging from the roof: 4 vertical tubes.
For i In {0:3}
  Cylinder(t) = {1.1 + 0.6 * i, 1.0, 5.3, 0, 0, H - 5.3 + 0.1, r};
  t += 1;
EndFor

BooleanDifference(100) = { Volume{1}; Delete; }{ Volume{2, 3, 10:t-1}; Delete; };

Physical Volume("furnace", 1) = {100};
Physical Surface("walls", 1) = Boundary{ Volume{100}; };

Mesh.MeshSizeMin = 0.5 * h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 12;  // elements per 2 pi of curvature: resolves the tubes
