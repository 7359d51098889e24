// relax.cmd: minimise the Willmore energy under the datafile's constraints (tools/evolver-compare).
// 10 gradient steps (`g`, optimising step size) take the start towards the minimum, then
// Newton steps with line search (`hessian_seek`; moves along vertex normals, hessian_normal)
// until the relative energy change of one step is below reltol (datafile parameter).
// The stop on a small change matters on the torus: the Clifford torus is one of a
// 3-parameter family of Moebius-equivalent minimisers; the discrete energy is slightly
// indefinite along it (Evolver reports Hessian index 3) and further steps drift along the
// family instead of converging.
g 10;
for ( inx := 1 ; inx <= maxits ; inx += 1 ) {
    olde := total_energy;
    hessian_seek;
    if abs(olde - total_energy) < reltol*abs(olde) then break;
};
printf "RESULT willmore %.15g area %.15g vertices %d its %d\n", willmore.value, total_area, vertex_count, inx;
if body_count > 0 then printf "VOLUME %.15g\n", body[1].volume;
foreach vertex vv do printf "XYZ %.12g %.12g %.12g\n", vv.x, vv.y, vv.z;
q;
