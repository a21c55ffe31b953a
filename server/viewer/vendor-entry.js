// The viewer's browser libraries, bundled into static/vendor/vendor.js by vendor.sh (`make viewer-vendor`).
export * as THREE from "three";
export { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
export { decode as msgpackDecode, encode as msgpackEncode } from "@msgpack/msgpack";
