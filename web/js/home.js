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
        <li><a href="#fig=classify"><strong>Classify</strong> — rigid ⊂ similarity ⊂ affine ⊂ projective</a></li>
        <li><a href="#fig=solve"><strong>Solve</strong> — the matrix that maps 3 or 4 points to their images</a></li>
        <li><a href="#fig=ifs"><strong>IFS 2D</strong> — the chaos game, Sierpinski, fern, dragon</a></li>
        <li><a href="#fig=ifs3d"><strong>IFS 3D</strong> — tetrahedron, Menger sponge, as points and cubes</a></li>
        <li><a href="#ws=index"><strong>Worksheets</strong> — checked exercises that name your mistake</a></li>
      </ul>
    </section>`;
}
