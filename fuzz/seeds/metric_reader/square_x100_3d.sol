MeshVersionFormatted 2
Dimension 3
SolAtVertices
9
1 3
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
100 0 1 0 0 1
End
