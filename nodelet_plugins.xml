<library path="lib/libbala_frame_capture_nodelet">
  <class name="bala/FrameCapture" type="bala::FrameCaptureNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Samples a camera stream at one frame per period (by header stamp), converts it to
      RGB, centre-crops and resizes it (default 227x227) and publishes it on /bala/frame.
    </description>
  </class>
</library>
