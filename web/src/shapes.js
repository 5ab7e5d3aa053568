// Preview meshes, interleaved position (3), normal (3), uv (2): the unit square of a bake, a
// unit sphere (uv = longitude, latitude) and a torus of radii 1 and 0.4, as `proctex render`'s
// objects are.
function grid(nu, nv, at) {
  const vertices = [], indices = [];
  for (let j = 0; j <= nv; ++j)
    for (let i = 0; i <= nu; ++i) vertices.push(...at(i / nu, j / nv));
  for (let j = 0; j < nv; ++j)
    for (let i = 0; i < nu; ++i) {
      const a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      indices.push(a, b, d, a, d, c);
    }
  return { vertices: new Float32Array(vertices), indices: new Uint32Array(indices) };
}

export function meshFor(shape) {
  if (shape === 'sphere')
    return grid(96, 48, (u, v) => {
      const phi = 2 * Math.PI * u, theta = Math.PI * (v - 0.5);
      const x = Math.cos(theta) * Math.cos(phi), y = Math.sin(theta), z = Math.cos(theta) * Math.sin(phi);
      return [x, y, z, x, y, z, u, v];
    });
  if (shape === 'torus')
    return grid(128, 48, (u, v) => {
      const a = 2 * Math.PI * u, b = 2 * Math.PI * v, R = 1, r = 0.4;
      const nx = Math.cos(b) * Math.cos(a), ny = Math.sin(b), nz = Math.cos(b) * Math.sin(a);
      return [(R + r * Math.cos(b)) * Math.cos(a), r * ny, (R + r * Math.cos(b)) * Math.sin(a), nx, ny, nz, u, v];
    });
  return grid(1, 1, (u, v) => [u, v, 0, 0, 0, 1, u, v]);
}
