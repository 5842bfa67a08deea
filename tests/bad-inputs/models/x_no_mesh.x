xof 0303txt 0032
