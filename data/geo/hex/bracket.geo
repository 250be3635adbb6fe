// A mounting plate with every edge filleted, two bolt holes and a boss:
// the curved fillets and holes put poor hexes on the boundary, as real CAD
// parts do. Meshed all-hex by scripts/make_hex_meshes.sh.
SetFactory("OpenCASCADE");
h = DefineNumber[0.06, Name "mesh size"];
Box(1) = {0, 0, 0, 1.2, 0.5, 0.2};
p() = Fillet{1}{1:12}{0.05};
Cylinder(10) = {0.25, 0.25, -0.1, 0, 0, 0.4, 0.08};
Cylinder(11) = {0.95, 0.25, -0.1, 0, 0, 0.4, 0.08};
q() = BooleanDifference{ Volume{p(0)}; Delete; }{ Volume{10, 11}; Delete; };
Cylinder(12) = {0.6, 0.25, 0.15, 0, 0, 0.2, 0.12};
BooleanUnion{ Volume{q(0)}; Delete; }{ Volume{12}; Delete; }
Mesh.CharacteristicLengthMax = h;
