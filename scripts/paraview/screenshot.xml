<?xml version="1.0" ?>
<!-- ParaView's XML test script (no Python): captures the view of the loaded state at 1600 x 400 pixels.
     The baseline does not exist, so ParaView writes the captured picture to the test directory under the
     baseline's name (scripts/paraview.sh - -screenshot). The object is the view's viewport in ParaView 5.11. -->
<pqevents>
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="screenshot.png" width="1600" height="400" />
</pqevents>
