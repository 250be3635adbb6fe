// Tire-like stand-in for the paper's tire incinerator (Table 13): a hollow
// torus, i.e. the solid between two coaxial tori of the same centre-line
// radius. Units: metres.
SetFactory("OpenCASCADE");

R = 1.0;        // centre-line radius
r_out = 0.42;   // outer tube radius
r_in = 0.16;    // inner (hollow) tube radius
h = DefineNumber[0.085, Name "mesh size"];

Torus(1) = {0, 0, 0, R, r_out};
Torus(2) = {0, 0, 0, R, r_in};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

Physical Volume("rubber", 1) = {3};
Physical Surface("surface", 1) = Boundary{ Volume{3}; };

Mesh.MeshSizeMin = 0.5 * h;
Mesh.MeshSizeMax = h;
