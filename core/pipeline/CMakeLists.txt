gw_core_module(pipeline DEPS evaluation execution architecture perception grasp camera simulation sources tracking target control polygon bspline)
