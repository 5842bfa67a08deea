xof 0303txt 0016
Mesh M { 0; 0; }
