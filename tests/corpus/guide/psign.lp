#heuristic a. [1,sign]
{a}.
