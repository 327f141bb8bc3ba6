//! The thin wasm-bindgen face over cobweb-codec and cobweb-gltf. (Being written.)
