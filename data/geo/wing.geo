// Wing stand-in for the paper's ONERA M6 mesh (Table 13): a swept, tapered
// wing with a symmetric NACA 0012-like section, attached to the flat wall
// y = 0 of a box. The domain is the box minus the wing. Units: root chords.
SetFactory("OpenCASCADE");

c_root = 1.0;   // root chord
taper = 0.56;   // tip chord / root chord
span = 1.5;     // semi-span (y)
sweep = 30;     // leading-edge sweep, degrees
t = 0.12;       // thickness / chord
h_far = DefineNumber[0.5, Name "far-field size"];
h_wing = DefineNumber[0.06, Name "size at the wing"];

// One closed section wire: chord c, leading edge at (x0, y0, 0).
// n points per side on a cosine spacing; the trailing edge is sharp.
Macro Section
  n = 24;
  pts[] = {};
  For i In {0:n}
    xc = 0.5 * (1 - Cos(Pi * i / n));
    yt = 5 * t * (0.2969 * Sqrt(xc) - 0.1260 * xc - 0.3516 * xc^2 + 0.2843 * xc^3 - 0.1036 * xc^4);
    If (i == n)
      yt = 0;
    EndIf
    p = newp; Point(p) = {x0 + c * xc, y0, c * yt}; pts[] += p;
  EndFor
  For i In {n-1:1:-1}
    xc = 0.5 * (1 - Cos(Pi * i / n));
    yt = 5 * t * (0.2969 * Sqrt(xc) - 0.1260 * xc - 0.3516 * xc^2 + 0.2843 * xc^3 - 0.1036 * xc^4);
    p = newp; Point(p) = {x0 + c * xc, y0, -c * yt}; pts[] += p;
  EndFor
  pts[] += pts[0];
  s = newc; Spline(s) = {pts[{0:n}]};
  s2 = newc; Spline(s2) = {pts[{n:2*n}]};
  w = newll; Wire(w) = {s, s2};
Return

// (Call must stand on its own line: Gmsh resumes after the line.)
x0 = 0; y0 = 0; c = c_root;
Call Section;
w_root = w;
x0 = span * Tan(sweep * Pi / 180); y0 = span; c = c_root * taper;
Call Section;
w_tip = w;
ThruSections(1) = {w_root, w_tip};

Box(2) = {-2.5, 0, -2.5, 6.5, 3.5, 5.0};
BooleanDifference(3) = { Volume{2}; Delete; }{ Volume{1}; Delete; };

Physical Volume("air", 1) = {3};
Physical Surface("boundary", 1) = Boundary{ Volume{3}; };

// Fine near the wing, coarse at the far field.
wing_surfaces[] = Surface In BoundingBox{-0.02, -0.02, -0.1, 1.5, span + 0.02, 0.1};
Field[1] = Distance;
Field[1].SurfacesList = {wing_surfaces[]};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_wing;
Field[2].SizeMax = h_far;
Field[2].DistMin = 0.05;
Field[2].DistMax = 2.0;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
