"""The VirtualHome side of CLMASP: the data directory, task instances, the simulator
adapter, the ASP world model, its agreement with the simulator, and script lines."""
