gw_core_module(perception DEPS common architecture)
