// energy.cmd: Willmore energy of the unit sphere's inscribed icosphere (tools/evolver-compare).
// The datafile defines `parameter nrefine`; each `r` splits every facet in four, and the new
// midpoints are pushed out radially onto the unit sphere, so the vertices are those of
// memshell's generator `icosphere:R=1,level=nrefine`.
for ( inx := 1 ; inx <= nrefine ; inx += 1 ) {
    r;
    foreach vertex vv do {
        rr := sqrt(vv.x^2 + vv.y^2 + vv.z^2);
        vv.x := vv.x/rr; vv.y := vv.y/rr; vv.z := vv.z/rr
    }
};
recalc;
printf "RESULT willmore %.15g area %.15g vertices %d its 0\n", willmore.value, total_area, vertex_count;
q;
