"""Skeleton plans (CLMASP paper, "Answer Set Planning with Skeleton Plans"): the language
and its semantics, parsing, the ASP encoding, the sources of initial plans (synthetic,
replay, LLM), and Semantic Grounding and Refinement with its embedding backends."""
