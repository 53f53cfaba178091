/* Every number at the bounds the parsers allow (weights 1e6, DEPTH 20): the pixels reach
   about 1e140, finite in double but beyond float's 3.4e38. Both tracers must still write the
   PNG (saturated white), not refuse it as "not a finite colour". */
#define DEPTH 20
#define SIZE 4
#define AOV 25
#define NSPHERE 2
AMBIENT = {1e6, 1e6, 1e6};
SPHERE = { 0,0,0, 1e6,1e6,1e6, 1, 1e6,1e6,0,0,1.5,
           0,0,0, 1e6,1e6,1e6, 2, 1e6,1e6,0,0,1.5 };
