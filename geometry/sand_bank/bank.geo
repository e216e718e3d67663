// A sand bank: the plane-strain prism of an embankment's half, for the static strength of a
// free face (cases/sand_bank). Profile in x-z: a level crest from x = 0 (the mirror plane of
// the whole bank) to x = crest, then the face down at `slope` to the toe on z = 0; extruded
// across y from -width/2 to width/2 (the case's two mirrors make it plane strain).
SetFactory("OpenCASCADE");
Geometry.OCCTargetUnit = "M";
// Parameters: a value given on the command line (-setnumber NAME VALUE) wins.
If (!Exists(slope))  slope = 28; EndIf    // face angle to the horizontal [deg]
If (!Exists(height)) height = 0.10; EndIf // crest height [m]
If (!Exists(crest))  crest = 0.05; EndIf  // crest length from the mirror plane x = 0 [m]
If (!Exists(width))  width = 0.10; EndIf  // extent across y [m]
If (!Exists(mesh_size)) mesh_size = 0.05; EndIf

toe = crest + height / Tan(slope * Pi / 180);
Point(1) = {0, -width/2, 0};
Point(2) = {toe, -width/2, 0};
Point(3) = {crest, -width/2, height};
Point(4) = {0, -width/2, height};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Extrude {0, width, 0} { Surface{1}; }

Mesh.MeshSizeMax = mesh_size;
Mesh.MeshSizeMin = 0;
