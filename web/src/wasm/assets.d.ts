// Vite's `?url` imports, declared here so the worker realm needs no DOM types.
declare module '*?url' {
  const url: string;
  export default url;
}
