gw_core_module(evaluation DEPS execution grasp perception sources common)
