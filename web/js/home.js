// home.js — the landing page: what the lab holds, with links into each figure and the worksheets.
export function mount(container) {
  container.innerHTML = `
    <section class="home">
      <h1>transformlab</h1>
      <p>An interactive lab for the transformations lecture: 2D transforms as 3×3 homogeneous matrices,
         iterated function systems, and worksheets that check your answers.</p>
      <ul class="home-cards">
        <li><a href="#fig=compose"><strong>Compose</strong> — why T·S ≠ S·T</a></li>
        <li><a href="#fig=invert"><strong>Invert</strong> — M and M⁻¹, and what collapses when det = 0</a></li>
        <li><a href="#fig=linearity"><strong>Linearity</strong> — L(p + q) = L(p) + L(q), and why translation fails</a></li>
        <li><a href="#fig=reflect"><strong>Reflect</strong> — mirrors across the axes and a line: det &lt; 0</a></li>
        <li><a href="#fig=vectors"><strong>Points and vectors</strong> — w = 1 and w = 0, and what a sum is</a></li>
        <li><a href="#fig=classify"><strong>Classify</strong> — rigid ⊂ similarity ⊂ affine ⊂ projective</a></li>
        <li><a href="#fig=frame"><strong>Frame</strong> — the columns of a matrix as a frame's axes and origin</a></li>
        <li><a href="#fig=interpret"><strong>Two readings</strong> — transform the object, or transform the frame</a></li>
        <li><a href="#fig=compose&amp;chain=R(45);T(1,0);S(2,1)"><strong>Chain</strong> — more than two factors, the running product right to left</a></li>
        <li><a href="#fig=classify&amp;m=R(45)%20S(1,2)%20R(-45)&amp;decomp=svd"><strong>Decompositions</strong> — SVD, polar and eigenvectors on the unit circle</a></li>
        <li><a href="#fig=solve"><strong>Solve</strong> — the matrix that maps 3 or 4 points to their images</a></li>
        <li><a href="#fig=rotate3d"><strong>Rotations in 3D</strong> — Euler angles, gimbal lock, axis–angle and quaternions</a></li>
        <li><a href="#fig=rodrigues"><strong>Rodrigues</strong> — a turn about any axis as three terms acting on v</a></li>
        <li><a href="#fig=slerp"><strong>Interpolating rotations</strong> — Euler angles, matrix lerp and slerp; q and −q</a></li>
        <li><a href="#fig=hierarchy"><strong>Hierarchy</strong> — a skeleton drawn with a matrix stack, step by step</a></li>
        <li><a href="#fig=camera"><strong>Camera</strong> — look-at, the frustum or the ortho box, the camera's picture, picking, and the morph into the NDC cube</a></li>
        <li><a href="#fig=projection"><strong>Projection</strong> — the image plane at z = d or the eye at −d, and d → ∞ (orthographic)</a></li>
        <li><a href="#fig=vanishing"><strong>Vanishing points</strong> — parallel lines meet at their vanishing point; the horizon; one-, two- and three-point perspective</a></li>
        <li><a href="#fig=pipeline"><strong>Pipeline</strong> — one object from object space to world, eye, clip, NDC and the screen, step by step</a></li>
        <li><a href="#fig=ffd"><strong>Free-form deformation</strong> — a lattice bends straight lines; affine and projective maps keep them</a></li>
        <li><a href="#fig=ifs"><strong>IFS 2D</strong> — the chaos game, Sierpinski, fern, dragon</a></li>
        <li><a href="#fig=ifs3d"><strong>IFS 3D</strong> — tetrahedron, Menger sponge, as points and cubes</a></li>
        <li><a href="#ws=index"><strong>Worksheets</strong> — checked exercises that name your mistake</a></li>
      </ul>
    </section>`;
}
