// The camera of `bondsim-visual render` (visual/render/camera.cpp, frame_camera), so the
// page and the renderer show the same picture for the same options: VTK's azimuth and
// elevation about the target, the default target at the framing sphere's centre, the
// default distance fitting the sphere in the narrower field of view, the same clip planes.

const radians = (deg) => (deg * Math.PI) / 180;

export function frameCamera(sphere, options, aspect) {
  const target = options.target ?? sphere.center;
  const az = radians(options.azimuth), el = radians(options.elevation);
  const towardEye = [Math.sin(az) * Math.cos(el), Math.sin(el), Math.cos(az) * Math.cos(el)];
  // The derivative in elevation: an up vector even straight above or below.
  const up = [-Math.sin(az) * Math.sin(el), Math.cos(el), -Math.cos(az) * Math.sin(el)];
  const reach = Math.hypot(sphere.center[0] - target[0], sphere.center[1] - target[1], sphere.center[2] - target[2]) +
                sphere.radius;
  const halfY = 0.5 * radians(options.fov);
  const halfX = Math.atan(Math.tan(halfY) * aspect);
  const distance = options.distance ?? reach / Math.sin(Math.min(halfY, halfX));
  const eye = target.map((x, i) => x + distance * towardEye[i]);
  return { eye, target, up, fov: options.fov, reach, ...clipPlanes(distance, reach) };
}

// Room for the floor grid, as the renderer leaves it.
export function clipPlanes(distance, reach) {
  return { near: Math.max(distance - 2 * reach, distance / 100), far: distance + 2 * reach };
}
