MeshVersionFormatted 2
Dimension 2
SolAtVertices
8
1 3
100 0 1
100 0 1
100 0 1
100 0 1
100 0 1
100 0 1
100 0 1
100 0 1
