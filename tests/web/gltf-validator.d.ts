// The part of Khronos's glTF validator (npm gltf-validator, shipped without types) the tests use.
declare module 'gltf-validator' {
  interface Message {
    code: string;
    message: string;
    severity: number;
    pointer?: string;
  }
  interface Report {
    issues: { numErrors: number; numWarnings: number; numInfos: number; messages: Message[] };
  }
  const validator: { validateBytes(data: Uint8Array): Promise<Report> };
  export default validator;
}
