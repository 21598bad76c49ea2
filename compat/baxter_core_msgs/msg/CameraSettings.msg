# Resolution, frame rate and controls of a camera to open.
int32 width
int32 height
float32 fps
CameraControl[] controls
