p(@test(21)).
