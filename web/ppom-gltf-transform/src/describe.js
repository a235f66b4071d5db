// Names of glTF objects for warnings: a user reading "dropped the shell of mesh "rock" (meshes[3])
// primitive 1" can find the object in the input and in the output.
import { Mesh } from '@gltf-transform/core';

export function describeMeshPrimitive(meshName, meshIndex, primitiveIndex) {
  const name = meshName ? `mesh "${meshName}" ` : 'mesh ';
  return `${name}(meshes[${meshIndex}]) primitive ${primitiveIndex}`;
}

/** The primitive as mesh + index in the document as it is now (a primitive may be in several meshes). */
export function describePrimitive(document, primitive) {
  const meshes = document.getRoot().listMeshes();
  const places = primitive
    .listParents()
    .filter((parent) => parent instanceof Mesh)
    .map((mesh) => describeMeshPrimitive(mesh.getName(), meshes.indexOf(mesh), mesh.listPrimitives().indexOf(primitive)));
  return places.length ? places.join(', ') : 'a primitive of no mesh';
}
