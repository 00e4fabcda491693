gw_core_module(pipeline DEPS evaluation architecture perception grasp camera simulation sources tracking target control polygon bspline)
