MeshVersionFormatted 2
Dimension 2
SolAtVertices
9
1 1
0.5
0.5
0.5
0.5
0.5
0.5
0.5
0.5
0.5
End
