<?xml version="1.0" encoding="UTF-8"?>
<!-- A saved workbench session (File > Save session): JSON, opened by grasp-workbench. Its icon
     is the theme's application-x-grasp-workbench-session (the application icon, installed so). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-grasp-workbench-session">
    <comment>Grasp Workbench session</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.gwsession"/>
  </mime-type>
</mime-info>
