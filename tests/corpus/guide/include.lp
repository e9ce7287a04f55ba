#include "bird.lp".
