xof 0303txt 0032
Frame Root {
  FrameTransformMatrix { 1,0,0,0, 1,1,0,0, 0,0,1,0, 0,0,0,1;; }
 Mesh M {
    3; 0;0;0;, 1;0;0;, 0;1;0;;
    1; 3;0,1,2;;
 }
}
