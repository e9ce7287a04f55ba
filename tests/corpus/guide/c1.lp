{c(1)}.
#show c/1.
