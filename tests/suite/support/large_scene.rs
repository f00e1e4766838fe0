//! A generated scene of about `bytes` bytes: a chain of rigid bodies on springs, one
//! `[[component]]` and one `[[element]]` per link, so the file has many keys (the loader's line
//! index is what a large file exercises). Shared by `tests/suite/scene_loading.rs` and
//! `benches/scene.rs`.

/// The scene text, and the number of links.
pub fn chain_scene(bytes: usize) -> (String, usize) {
    let mut s = String::from(
        "name = \"generated chain\"\n\n[simulation]\nduration = \"1 ms\"\n\n[output]\nrate = \"1 kHz\"\n",
    );
    let mut links = 0;
    while s.len() < bytes {
        let a = if links == 0 { "ground".to_string() } else { format!("b{}", links - 1) };
        s.push_str(&format!(
            "\n[[component]]\ntype = \"rigid_body\"\nname = \"b{links}\"\nmass = \"1 kg\"\n\
             inertia = [\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]\n\
             position = [\"{links} m\", \"0 m\", \"0 m\"]\n\
             \n[[element]]\ntype = \"spring_damper\"\nname = \"s{links}\"\na = \"{a}\"\nb = \"b{links}\"\n\
             stiffness = {{ x = \"1e5 N/m\", y = \"1e5 N/m\", z = \"1e5 N/m\" }}\n\
             damping = {{ x = \"1 N s/m\", y = \"1 N s/m\", z = \"1 N s/m\" }}\n"
        ));
        links += 1;
    }
    (s, links)
}
