xof 0303txt 0032
Frame Root {
 Mesh M {
    3; 0;0;0;, 1;0;0;, 0;1;0;;
    1; 3;0,1,2;;
 }
}
AnimationSet A {
  Animation { {Root}
    AnimationKey { 0; 1; 0;3;1,0,0;;; }
  }
}
