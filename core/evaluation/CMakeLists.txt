gw_core_module(evaluation DEPS grasp perception sources common)
