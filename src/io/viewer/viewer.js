// grasp's viewer: one plan (the object, the selected grasp's fingers, palm, forces,
// friction cones, the load and its wrench axis, the TCP and flange frames) or a
// gallery of batch results. Runs offline from the page's own data: window.GRASP_DATA,
// written by `grasp view` / `grasp plan --html` (src/io/viewer.cpp). Units: metres
// and newtons, everything in the object frame O.
//
// The page reports its state in <body data-...> for tests and scripts:
//   data-state = "ready" | "error", data-error = the message,
//   plan: data-grasps, data-selected (rank), data-contacts, data-triangles;
//   gallery: data-items, data-rendered, data-errors;
//   both: data-resources, how many resources the page loaded from elsewhere (the
//   Resource Timing API; 0 for a self-contained page) and data-resource-list.
(function () {
  "use strict";
  const body = document.body;
  window.addEventListener("error", (e) => fail(e.message || String(e)));

  function fail(message) {
    body.dataset.state = "error";
    body.dataset.error = message;
    const el = document.getElementById("error");
    if (el) {
      el.textContent = "Error: " + message;
      el.hidden = false;
    }
  }

  // ---------------------------------------------------------------------------
  // Data

  function decode(base64, Type) {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    return new Type(bytes.buffer);
  }

  function v3(a) {
    return new THREE.Vector3(a[0], a[1], a[2]);
  }

  // Column k of a row-major 3x3 matrix.
  function column(m, k) {
    return new THREE.Vector3(m[0][k], m[1][k], m[2][k]);
  }

  function objectGeometry(mesh) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(decode(mesh.vertices, Float32Array), 3));
    g.setIndex(new THREE.BufferAttribute(decode(mesh.triangles, Uint32Array), 1));
    g.computeVertexNormals();
    g.computeBoundingBox();
    g.computeBoundingSphere();
    return g;
  }

  // Green (no friction used) through yellow to red (at the cone's edge or past it).
  function frictionColour(ratio) {
    if (!(ratio >= 0)) return new THREE.Color(0x8040ff);  // pulls or unknown: violet
    const t = Math.min(ratio, 1);
    return new THREE.Color().setHSL((1 - t) * 0.33, 0.85, 0.5);
  }

  function fmt(x, digits) {
    return x === null || x === undefined ? "-" : Number(x).toPrecision(digits || 3);
  }

  // ---------------------------------------------------------------------------
  // Shapes

  function alongY(from, to) {
    // The quaternion that turns +Y onto the direction from -> to.
    const d = new THREE.Vector3().subVectors(to, from).normalize();
    return new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), d);
  }

  function cylinder(from, to, radius, material) {
    const length = from.distanceTo(to);
    const m = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 24, 1), material);
    m.position.copy(from).add(to).multiplyScalar(0.5);
    m.quaternion.copy(alongY(from, to));
    return m;
  }

  function sphere(centre, radius, material) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(radius, 24, 16), material);
    m.position.copy(centre);
    return m;
  }

  // An arrow for a force f [N] acting AT point p: it ends at p. A solid shaft and
  // head (a line would be one pixel wide, lost inside the fingers).
  function forceArrow(p, f, scale, colour, radius) {
    const length = f.length() * scale;
    if (!(length > 0)) return null;
    const dir = f.clone().normalize();
    const tail = p.clone().addScaledVector(dir, -length);
    const head = Math.min(0.3 * length, 6 * radius);
    const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.6 });
    const group = new THREE.Group();
    const neck = p.clone().addScaledVector(dir, -head);
    if (length > head) group.add(cylinder(tail, neck, radius, material));
    const cone = new THREE.Mesh(new THREE.ConeGeometry(2.2 * radius, head, 16), material);
    cone.quaternion.copy(alongY(neck, p));
    cone.position.copy(neck).addScaledVector(dir, head / 2);
    group.add(cone);
    return group;
  }

  // One URDF collision shape, in its own frame (three.js cylinders run along Y,
  // URDF's along Z).
  function shapeGeometry(shape) {
    if (shape.kind === "box") return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    if (shape.kind === "sphere") return new THREE.SphereGeometry(shape.radius, 24, 16);
    if (shape.kind === "cylinder") {
      const g = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24, 1);
      g.rotateX(Math.PI / 2);
      return g;
    }
    return objectGeometry(shape.mesh);
  }

  // The hand's links at one posture: poses are column-major 4x4 arrays.
  function handLinks(hand, poses, material) {
    const group = new THREE.Group();
    hand.shapes.forEach((shape, i) => {
      if (!shape.geometry) shape.geometry = shapeGeometry(shape);
      const m = new THREE.Mesh(shape.geometry, material);
      m.matrixAutoUpdate = false;
      m.matrix.fromArray(poses[i]);
      group.add(m);
    });
    return group;
  }

  function axes(R, origin, size, opacity) {
    const g = new THREE.Group();
    const colours = [0xe53935, 0x43a047, 0x1e88e5];
    for (let k = 0; k < 3; ++k) {
      const dir = column(R, k);
      const a = new THREE.ArrowHelper(dir, v3(origin), size, colours[k], 0.2 * size, 0.1 * size);
      if (opacity < 1) {
        a.line.material.transparent = true;
        a.line.material.opacity = opacity;
      }
      g.add(a);
    }
    return g;
  }

  // ---------------------------------------------------------------------------
  // The plan view

  function objectScene(plan, mesh) {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f5f7);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, 2, 3);
    scene.add(sun);
    const geometry = objectGeometry(mesh);
    const material = new THREE.MeshStandardMaterial({
      color: 0xb0b6c0,
      roughness: 0.8,
      metalness: 0.0,
      side: THREE.DoubleSide,
      transparent: true,
      opacity: 0.85,
    });
    const object = new THREE.Mesh(geometry, material);
    scene.add(object);
    return { scene, object, material, geometry };
  }

  function buildGrasp(plan, g, size, show, links) {
    const group = new THREE.Group();
    const hand = plan.hand;
    const r = hand.finger_radius;
    const arrowRadius = Math.max(size / 400, 0.0008);
    const mu = plan.settings.mu;
    let fmax = 0;
    for (const c of g.contacts) fmax = Math.max(fmax, v3(c.force).length());
    const scale = fmax > 0 ? (0.35 * size) / fmax : 0;
    const finger = new THREE.MeshStandardMaterial({ color: 0x3d5afe, roughness: 0.5 });
    const tipMaterial = (ratio) =>
      new THREE.MeshStandardMaterial({ color: frictionColour(ratio), roughness: 0.4 });
    if (links) {
      // A URDF hand: its links at the grasp, and on request at the pre-grasp.
      const metal = new THREE.MeshStandardMaterial({ color: 0x4f6bed, roughness: 0.5 });
      group.add(handLinks(links.hand, links.poses.grasp, metal));
      if (show.pregrasp) {
        const ghost = new THREE.MeshStandardMaterial({
          color: 0x5c6bc0, transparent: true, opacity: 0.3, depthWrite: false });
        group.add(handLinks(links.hand, links.poses.pregrasp, ghost));
      }
    }
    for (const c of g.contacts) {
      const p = v3(c.position), n = v3(c.normal).normalize(), a = v3(c.approach).normalize();
      const ratio = c.tan_phi === null ? NaN : c.tan_phi / mu;
      if (links) {
        // The contact, coloured by the friction it uses.
        group.add(sphere(p, Math.max(size / 120, 0.0015), tipMaterial(ratio)));
      } else {
        const tip = p.clone().addScaledVector(n, r + hand.clearance);
        const base = tip.clone().addScaledVector(a, hand.finger_length);
        group.add(sphere(tip, r, tipMaterial(ratio)));
        group.add(cylinder(tip, base, r, finger));
        group.add(sphere(base, r, finger));
      }
      const arrow = forceArrow(p, v3(c.force), scale, 0x111111, arrowRadius);
      if (arrow) group.add(arrow);
      if (show.paper) {
        const eq = forceArrow(p, v3(c.equilibrating_force), scale, 0x00897b, arrowRadius);
        const it = forceArrow(p, v3(c.interaction_force), scale, 0xf57c00, arrowRadius);
        if (eq) group.add(eq);
        if (it) group.add(it);
      }
      if (show.cones) {
        // The cone of forces the finger may press with, drawn outward from the
        // contact (its mirror image, inside the object, holds the forces ON it).
        const h = 0.25 * size;
        const cone = new THREE.Mesh(
          new THREE.ConeGeometry(h * mu, h, 32, 1, true),
          new THREE.MeshBasicMaterial({
            color: frictionColour(ratio),
            transparent: true,
            opacity: 0.3,
            side: THREE.DoubleSide,
            depthWrite: false,
          }),
        );
        // ConeGeometry's apex is at +h/2 on Y: turn -Y onto n, apex at p.
        cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), n);
        cone.position.copy(p).addScaledVector(n, h / 2);
        group.add(cone);
      }
    }
    // The palm disc, along z_H from the contact centroid.
    if (hand.palm) {
      const zH = column(g.pose.matrix, 2);
      const centre = v3(g.pose.position).addScaledVector(zH, hand.palm.offset);
      const half = zH.clone().multiplyScalar(hand.palm.thickness / 2);
      group.add(
        cylinder(
          centre.clone().sub(half),
          centre.clone().add(half),
          hand.palm.radius,
          new THREE.MeshStandardMaterial({ color: 0x5c6bc0, transparent: true, opacity: 0.55 }),
        ),
      );
    }
    // The TCP and flange frames.
    group.add(axes(g.tcp.matrix, g.tcp.position, 0.3 * size, 1));
    group.add(axes(g.flange.matrix, g.flange.position, 0.2 * size, 0.6));
    return group;
  }

  function buildLoad(plan, g, size) {
    const group = new THREE.Group();
    const f = v3(plan.load.force);
    if (f.length() > 0) {
      const dir = f.clone().normalize();
      const length = 0.5 * size;
      const p = v3(plan.load.point);
      group.add(new THREE.ArrowHelper(dir, p, length, 0xd81b60, 0.2 * length, 0.1 * length));
    }
    const w = g.wrench_axis;
    if (w && w.direction && w.point && w.direction[0] !== null) {
      const d = v3(w.direction).normalize();
      const p = v3(w.point);
      const pts = [p.clone().addScaledVector(d, -size), p.clone().addScaledVector(d, size)];
      const line = new THREE.Line(
        new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineDashedMaterial({ color: 0xd81b60, dashSize: size / 40, gapSize: size / 60 }),
      );
      line.computeLineDistances();
      group.add(line);
    }
    return group;
  }

  function listItem(g) {
    const li = document.createElement("li");
    li.dataset.rank = g.rank;
    li.innerHTML =
      `<b>#${g.rank}</b> score ${fmt(g.score)} ` +
      `<span class="${g.holds ? "ok" : "bad"}">${g.holds ? "holds" : "does not hold"}</span><br>` +
      `max ${fmt(g.max_normal_force)} N, eps ${fmt(g.epsilon)}, ` +
      `x${fmt(g.capacity && g.capacity.load_multiple)} load, ${g.strategy}`;
    return li;
  }

  function details(plan, g) {
    const mu = plan.settings.mu;
    let html = `<h3>Grasp #${g.rank}</h3><table><tr><th></th><th>force N</th><th>tan&phi;/&mu;</th></tr>`;
    g.contacts.forEach((c, i) => {
      const ratio = c.tan_phi === null ? null : c.tan_phi / mu;
      html += `<tr><td>${i}</td><td>${fmt(v3(c.force).length())}</td><td>${fmt(ratio, 2)}</td></tr>`;
    });
    html += "</table>";
    html += `<p>force closure ${g.force_closure ? "yes" : "no"}, forces from ${g.forces_from}` +
      (g.opening !== null ? `, opening ${fmt(g.opening * 1000)} mm` : "") + "</p>";
    return html;
  }

  function viewPlan(item) {
    const plan = item.plan;
    const grasps = plan.grasps || [];
    document.getElementById("title").textContent =
      `${plan.mesh.file}: ${grasps.length} grasps, ${plan.mesh.triangles} triangles`;
    const canvas = document.getElementById("view");
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    const world = objectScene(plan, item.mesh);
    const bounds = world.geometry.boundingSphere;
    const size = 2 * bounds.radius;
    const camera = new THREE.PerspectiveCamera(40, 1, size / 100, size * 100);
    const target = bounds.center.clone();
    camera.up.set(0, 0, 1);
    camera.position.copy(target).add(new THREE.Vector3(1.3, -1.8, 1.1).multiplyScalar(size));
    const controls = new THREE.OrbitControls(camera, canvas);
    controls.target.copy(target);
    controls.update();

    const show = { paper: false, cones: true, pregrasp: false };
    const hand = item.hand && !item.hand.error ? item.hand : null;
    if (item.hand && item.hand.error) document.getElementById("details").textContent = item.hand.error;
    // Frame the object and the hand at the first grasp.
    if (hand && grasps.length > 0) {
      const box = new THREE.Box3().setFromObject(world.object);
      const links = handLinks(hand, hand.poses[0].grasp, new THREE.MeshBasicMaterial());
      links.updateMatrixWorld(true);
      links.children.forEach((m) => {
        m.geometry.computeBoundingBox();
        box.union(m.geometry.boundingBox.clone().applyMatrix4(m.matrix));
      });
      const sphereAll = box.getBoundingSphere(new THREE.Sphere());
      target.copy(sphereAll.center);
      // The bounding sphere fills most of the 40-degree view.
      camera.position.copy(target).add(new THREE.Vector3(1.3, -1.8, 1.1).multiplyScalar(1.6 * sphereAll.radius));
      camera.far = 200 * sphereAll.radius;
      camera.updateProjectionMatrix();
      controls.target.copy(target);
      controls.update();
    }
    let selected = 0;
    let graspGroup = null, loadGroup = null;
    const list = document.getElementById("list");
    grasps.forEach((g, k) => {
      const li = listItem(g);
      li.addEventListener("click", () => select(k));
      list.appendChild(li);
    });

    function select(k) {
      if (grasps.length === 0) return;
      selected = (k + grasps.length) % grasps.length;
      if (graspGroup) world.scene.remove(graspGroup);
      if (loadGroup) world.scene.remove(loadGroup);
      const g = grasps[selected];
      graspGroup = buildGrasp(plan, g, size, show,
                              hand ? { hand, poses: hand.poses[selected] } : null);
      loadGroup = buildLoad(plan, g, size);
      world.scene.add(graspGroup);
      world.scene.add(loadGroup);
      Array.from(list.children).forEach((li, i) => li.classList.toggle("selected", i === selected));
      document.getElementById("details").innerHTML = details(plan, g);
      body.dataset.selected = g.rank;
      body.dataset.contacts = g.contacts.length;
      body.dataset.links = hand ? hand.shapes.length : 0;
      body.dataset.pregrasp = show.pregrasp ? "shown" : "hidden";
      render();
    }

    function resize() {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
      render();
    }

    function render() {
      renderer.render(world.scene, camera);
    }

    controls.addEventListener("change", render);
    window.addEventListener("resize", resize);
    window.addEventListener("keydown", (e) => {
      if (e.key === "ArrowDown" || e.key === "j" || e.key === "n") select(selected + 1);
      else if (e.key === "ArrowUp" || e.key === "k") select(selected - 1);
      else if (e.key === "p") { show.paper = !show.paper; sync(); select(selected); }
      else if (e.key === "c") { show.cones = !show.cones; sync(); select(selected); }
      else if (e.key === "g") { show.pregrasp = !show.pregrasp; sync(); select(selected); }
      else if (e.key === "t") {
        world.material.opacity = world.material.opacity < 1 ? 1 : 0.85;
        render();
      } else return;
      e.preventDefault();
    });
    document.getElementById("paper").addEventListener("change", (e) => {
      show.paper = e.target.checked;
      select(selected);
    });
    document.getElementById("cones").addEventListener("change", (e) => {
      show.cones = e.target.checked;
      select(selected);
    });
    document.getElementById("pregrasp").addEventListener("change", (e) => {
      show.pregrasp = e.target.checked;
      select(selected);
    });
    // The checkboxes follow the keys.
    function sync() {
      document.getElementById("paper").checked = show.paper;
      document.getElementById("cones").checked = show.cones;
      document.getElementById("pregrasp").checked = show.pregrasp;
    }
    resize();
    select(0);
    body.dataset.grasps = grasps.length;
    body.dataset.triangles = item.mesh.triangle_count;
  }

  // ---------------------------------------------------------------------------
  // The gallery: one renderer draws each object with its best grasp into an image.

  function viewGallery(items) {
    document.getElementById("title").textContent = `${items.length} objects`;
    document.getElementById("side").hidden = true;
    const grid = document.getElementById("gallery");
    grid.hidden = false;
    document.getElementById("view").hidden = true;
    const canvas = document.createElement("canvas");
    canvas.width = 320;
    canvas.height = 240;
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setSize(320, 240, false);
    let rendered = 0, errors = 0;
    for (const item of items) {
      const card = document.createElement("figure");
      const caption = document.createElement("figcaption");
      if (item.error) {
        ++errors;
        card.className = "error";
        // The loader's messages start with the path already.
        caption.textContent = item.error.startsWith(item.name) ? item.error : `${item.name}: ${item.error}`;
        card.appendChild(caption);
        grid.appendChild(card);
        continue;
      }
      const plan = item.plan;
      const world = objectScene(plan, item.mesh);
      const bounds = world.geometry.boundingSphere;
      const size = 2 * bounds.radius;
      const camera = new THREE.PerspectiveCamera(40, 320 / 240, size / 100, size * 100);
      camera.up.set(0, 0, 1);
      camera.position.copy(bounds.center).add(new THREE.Vector3(1.3, -1.8, 1.1).multiplyScalar(size));
      camera.lookAt(bounds.center);
      const best = (plan.grasps || [])[0];
      if (best) {
        const hand = item.hand && !item.hand.error ? item.hand : null;
        world.scene.add(buildGrasp(plan, best, size, { paper: false, cones: false, pregrasp: false },
                                   hand ? { hand, poses: hand.poses[0] } : null));
        world.scene.add(buildLoad(plan, best, size));
      }
      renderer.render(world.scene, camera);
      const img = document.createElement("img");
      img.src = canvas.toDataURL("image/png");
      img.alt = item.name;
      card.appendChild(img);
      caption.textContent = best
        ? `${item.name}: #1 score ${fmt(best.score)}, ${best.holds ? "holds" : "does not hold"}, ` +
          `max ${fmt(best.max_normal_force)} N`
        : `${item.name}: no grasp`;
      card.appendChild(caption);
      grid.appendChild(card);
      ++rendered;
      world.geometry.dispose();
    }
    body.dataset.items = items.length;
    body.dataset.rendered = rendered;
    body.dataset.errors = errors;
  }

  // Anything the page fetched (scripts, images, XHR, fetch), data: URLs aside.
  function reportResources() {
    const names = performance
      .getEntriesByType("resource")
      .map((e) => e.name)
      .filter((n) => !n.startsWith("data:"));
    body.dataset.resources = names.length;
    body.dataset.resourceList = names.join(" ");
  }

  try {
    const data = window.GRASP_DATA;
    if (!data || !data.items) throw new Error("the page has no data");
    if (data.mode === "gallery") viewGallery(data.items);
    else viewPlan(data.items[0]);
    // Ready once everything the page holds has loaded, with what it fetched counted.
    const ready = () => {
      reportResources();
      if (body.dataset.state !== "error") body.dataset.state = "ready";
    };
    if (document.readyState === "complete") ready();
    else window.addEventListener("load", ready);
  } catch (e) {
    fail(e && e.message ? e.message : String(e));
  }
})();
