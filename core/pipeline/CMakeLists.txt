gw_core_module(pipeline DEPS architecture perception grasp camera simulation sources tracking target control polygon bspline)
