xof 0303zzz 0032
Mesh M { 0; 0; }
