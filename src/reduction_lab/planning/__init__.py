"""The CLMASP planner: D* and its widening, the precheck, multi-shot search, the bounded
child process, certificates, and :func:`~reduction_lab.planning.planner.plan_instance`."""
