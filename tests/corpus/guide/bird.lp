bird(tweety).  chicken(tweety).
bird(tux).     penguin(tux).
