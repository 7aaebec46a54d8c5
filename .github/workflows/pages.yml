# The site built in the same container as CI and published on GitHub Pages from main:
# https://USER.github.io/REPO/ (README: Publish your own copy).
name: pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  pages: write
  id-token: write
concurrency:
  group: pages
  cancel-in-progress: true
jobs:
  build:
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - name: Install git (actions/checkout needs it for a full clone)
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Build the site
        run: |
          script/setup
          export NODE_PATH=/usr/share/nodejs
          cmake --preset web
          cmake --build --preset web
      - uses: actions/upload-pages-artifact@v3
        with:
          path: build/web/site/
  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
