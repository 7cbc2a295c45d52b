MeshVersionFormatted 2
Dimension 2
SolAtVertices
9
1 3
100 0 1
100 0 1
100 0 1
100 0 1
nan 0 1
100 0 1
100 0 1
100 0 1
100 0 1
